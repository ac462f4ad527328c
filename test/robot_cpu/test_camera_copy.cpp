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

TEST(CameraCopy, ScalingAveragesEachBlockFromMisalignedPlanes) {
  const int width = 8, height = 4, stride = 3 * width + 1;
  for (int offset = 0; offset < 4; ++offset) {
    std::vector<std::uint8_t> layer(static_cast<std::size_t>(stride * height + 3 * width + 4));
    for (int row = 0; row < height; ++row) {
      for (int x = 0; x < 3 * width; ++x)
        layer[static_cast<std::size_t>(offset + row * stride + x)] = static_cast<std::uint8_t>(10 * row + x);
    }
    openr::CameraLayer in{};
    in.width = width;
    in.height = height;
    in.row_stride = stride;
    in.y = layer.data() + offset;
    in.cr = in.y + width;
    in.cb = in.y + 2 * width;
    std::uint8_t out[3 * width * height];
    ASSERT_EQ(openr::scale_camera_layer(in, 1, out), 3 * width * height);
    EXPECT_EQ(out[width + 3], 10 + 3) << "scale 1 copies: Y row 1, column 3";
    EXPECT_EQ(out[width * height + 2], 2 + width) << "Cr plane, row 0, column 2";
    ASSERT_EQ(openr::scale_camera_layer(in, 2, out), 3 * (width / 2) * (height / 2));
    // Y block rows 0-1, columns 2-3: (2 + 3 + 12 + 13) / 4 = 7.5, rounded to 8.
    EXPECT_EQ(out[1], 8);
    // Cb block rows 2-3, columns 6-7. Cb starts 2 * width = 16 bytes into each row, so its
    // pixels there are 42, 43, 52, 53: (190 + 2) / 4 = 48.
    EXPECT_EQ(out[2 * (width / 2) * (height / 2) + (width / 2) + 3], 48);
    ASSERT_EQ(openr::scale_camera_layer(in, 4, out), 3 * 2 * 1);
  }
}
