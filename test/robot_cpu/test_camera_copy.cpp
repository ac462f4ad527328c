// The link's copy of a camera layer (robot/openr/link.cpp) from planes at every
// misalignment and with odd row strides, as the ERS-7's layer H lays them out (Y, Cr and
// Cb rows interleaved, each row followed by the other bands): a MIPS CPU traps on a
// misaligned word access, so a copy that ever went wider than the planes allow fails here
// under qemu (preset mipsel), as it would on the dog.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "link.hpp"

using namespace klopfdog;

TEST(CameraCopy, PlanesAtEveryMisalignmentArriveWhole) {
  static openr::LinkMailbox mailbox;  // static: it holds three full planes
  const int width = ers7::kCameraWidth, height = ers7::kCameraHeight - 1;
  for (int offset = 0; offset < 4; ++offset) {
    for (int stride : {width * 6 + 1, width * 6 + 3, width * 6}) {
      std::vector<std::uint8_t> layer(static_cast<std::size_t>(stride * height + 3 * width + 8));
      for (std::size_t i = 0; i < layer.size(); ++i)
        layer[i] = static_cast<std::uint8_t>((i * 131 + offset) >> 3);
      openr::CameraLayer in{};
      in.frame_number = 77u + static_cast<std::uint32_t>(offset);
      in.width = width;
      in.height = height;
      in.row_stride = stride;
      in.y = layer.data() + offset;
      in.cr = in.y + width;
      in.cb = in.y + 2 * width;
      mailbox.on_camera_layer(in);
      const openr::CameraLayer& out = mailbox.latest_camera_layer();
      ASSERT_EQ(out.frame_number, in.frame_number);
      ASSERT_EQ(out.row_stride, width);
      const std::uint8_t* planes_in[3] = {in.y, in.cr, in.cb};
      const std::uint8_t* planes_out[3] = {out.y, out.cr, out.cb};
      for (int p = 0; p < 3; ++p) {
        for (int row = 0; row < height; row += 17) {
          for (int x = 0; x < width; x += 13) {
            ASSERT_EQ(planes_out[p][row * width + x], planes_in[p][row * stride + x])
                << "plane " << p << " row " << row << " x " << x << " offset " << offset << " stride "
                << stride;
          }
        }
        ASSERT_EQ(planes_out[p][height * width - 1], planes_in[p][(height - 1) * stride + width - 1]);
      }
    }
  }
  EXPECT_EQ(mailbox.camera_layers(), 12);
}
