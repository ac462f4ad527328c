// The camera's image as OVirtualRobotComm.FbkImageSensor delivers it, and OFbkImage,
// which reads one band of one layer.
//
// Sources: OFbkImage.h and ODataFormats.h of the SDK (layers H, M, L, C; bands Y, Cr,
// Cb, CDT, Y_LH, Y_HL, Y_HH; the tag in the last row read by FieldCounter and
// ColorFrequency); Level2 Reference Guide 4.3 (OFbkImageInfo; "a counter number is
// stored in the last line of an image in each layer"; BAND_CDT for layer C, the
// colour bands for H, M, L); Sony's ImageObserver sample (odataFBK_YCrCb rows hold
// 3 bands, odataFBK_YCrCb_HPF rows 6, layer C one byte a pixel; layer H's four Y
// bands rebuild a 2w x 2h image, the CMOS's 416 x 320 of Model Information 3.2.1).
#include <OPENR/OFbkImage.h>

#include <cstring>

#include "internal.hpp"

namespace openr_host {

int bands_of(ODataType type) {
  if (type == odataFBK_YCrCb_HPF) return 6;
  if (type == odataFBK_YCrCb) return 3;
  return 1;  // odataFBK_CDT
}

namespace {
// A band's position in a row: Y_LL, Cr, Cb, Y_LH, Y_HL, Y_HH (CDT alone in layer C).
int band_position(OFbkImageBand band) {
  if (band <= ofbkimageBAND_Cb) return static_cast<int>(band);
  if (band == ofbkimageBAND_CDT) return 0;
  return static_cast<int>(band) - 1;
}
}  // namespace

const std::array<LayerShape, kImageLayers> kLayerShapes = {{
    {odataFBK_YCrCb_HPF, 208, 160},  // H
    {odataFBK_YCrCb, 104, 80},       // M
    {odataFBK_YCrCb, 52, 40},        // L
    {odataFBK_CDT, 104, 80},         // C
}};

OFbkImageVectorData* new_image_vector(Impl& impl, OPrimitiveID camera, MemoryRegionID* id,
                                      std::size_t* bytes) {
  const std::size_t info_bytes = sizeof(ODataVectorInfo) + kImageLayers * sizeof(OFbkImageInfo);
  std::size_t data_bytes = 0;
  for (const LayerShape& shape : kLayerShapes)
    data_bytes += static_cast<std::size_t>(bands_of(shape.type) * shape.width * shape.height);
  *bytes = info_bytes + data_bytes;
  *id = impl.allocate(*bytes);
  auto* vector = reinterpret_cast<OFbkImageVectorData*>(impl.memory[*id].get());
  std::memset(vector, 0, *bytes);
  vector->vectorInfo.memRegionID = *id;
  vector->vectorInfo.totalSize = *bytes;
  vector->vectorInfo.type = odataFBKIMAGE_VECTOR;
  vector->vectorInfo.infoOffset = sizeof(ODataVectorInfo);
  vector->vectorInfo.infoSize = kImageLayers * sizeof(OFbkImageInfo);
  vector->vectorInfo.maxNumData = kImageLayers;
  vector->vectorInfo.numData = kImageLayers;
  std::size_t offset = info_bytes;
  for (int layer = 0; layer < kImageLayers; ++layer) {
    const LayerShape& shape = kLayerShapes[static_cast<std::size_t>(layer)];
    OFbkImageInfo* info = vector->GetInfo(layer);
    info->type = shape.type;
    info->primitiveID = camera;
    info->dataOffset = offset;
    info->dataSize = static_cast<std::size_t>(bands_of(shape.type) * shape.width * shape.height);
    info->width = static_cast<std::size_t>(shape.width);
    info->height = static_cast<std::size_t>(shape.height);
    offset += info->dataSize;
  }
  return vector;
}

void write_tags(OFbkImageVectorData& image, std::uint16_t field_counter) {
  for (int layer = 0; layer < static_cast<int>(image.vectorInfo.numData); ++layer) {
    OFbkImageInfo* info = image.GetInfo(layer);
    const int bands = bands_of(info->type);
    const std::size_t row = static_cast<std::size_t>(bands) * info->width;
    byte* last = image.GetData(layer) + row * (info->height - 1);
    for (int band = 0; band < bands; ++band) {
      byte* tag = last + static_cast<std::size_t>(band) * info->width;
      std::memset(tag, 0, info->width);
      tag[0] = static_cast<byte>(field_counter & 0xff);
      tag[1] = static_cast<byte>(field_counter >> 8);
      // Bytes 4..11: colour frequencies of CDT channels 4..7, 0..3; no CDT is modelled: 0.
    }
  }
}

}  // namespace openr_host

// ---- OFbkImage ----

OFbkImage::OFbkImage(OFbkImageInfo* info, byte* data, OFbkImageBand band)
    : image_(0), width_(0), height_(0), skip_(0) {
  if (info == 0 || data == 0) return;
  const bool cdt = info->type == odataFBK_CDT;
  if (cdt != (band == ofbkimageBAND_CDT)) return;  // layer C takes BAND_CDT, the others a colour band
  const int bands = openr_host::bands_of(info->type);
  const int position = openr_host::band_position(band);
  if (position >= bands || band > ofbkimageBAND_Y_HH) return;
  width_ = static_cast<int>(info->width);
  height_ = static_cast<int>(info->height);
  skip_ = (bands - 1) * width_;
  image_ = data + position * width_;
}

OFbkImage::~OFbkImage() {}

OFbkImage& OFbkImage::operator=(const OFbkImage& other) {
  image_ = other.image_;
  width_ = other.width_;
  height_ = other.height_;
  skip_ = other.skip_;
  return *this;
}

longword OFbkImage::GetTagInfo() {
  if (image_ == 0) return 0;
  const byte* tag = image_ + (width_ + skip_) * (height_ - 1);
  return static_cast<longword>(tag[0]) | static_cast<longword>(tag[1]) << 8 |
         static_cast<longword>(tag[2]) << 16 | static_cast<longword>(tag[3]) << 24;
}
