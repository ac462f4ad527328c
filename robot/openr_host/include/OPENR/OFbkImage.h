/* klopfdog host OPEN-R: OFbkImage, one band of one camera layer. The last row of a
 * band is the frame's tag, not pixels: its first two bytes are the field counter,
 * bytes 4..11 the colour detection channels' frequencies (ColorFrequency). */
#ifndef KLOPFDOG_OPENR_OFBKIMAGE_H
#define KLOPFDOG_OPENR_OFBKIMAGE_H

#include <OPENR/ODataFormats.h>

/* The bands: Y (Y_LL), Cr, Cb; CDT for layer C; Y_LH, Y_HL, Y_HH in a high-pass layer. */
typedef longword OFbkImageBand;
const OFbkImageBand ofbkimageBAND_Y = 0;
const OFbkImageBand ofbkimageBAND_Cr = 1;
const OFbkImageBand ofbkimageBAND_Cb = 2;
const OFbkImageBand ofbkimageBAND_CDT = 3;
const OFbkImageBand ofbkimageBAND_Y_LH = 4;
const OFbkImageBand ofbkimageBAND_Y_HL = 5;
const OFbkImageBand ofbkimageBAND_Y_HH = 6;

class OFbkImage {
 public:
  OFbkImage(OFbkImageInfo* info, byte* data, OFbkImageBand band);
  ~OFbkImage();
  OFbkImage& operator=(const OFbkImage& fbk_image);

  bool IsValid() const { return image_ != 0 ? true : false; }
  byte* Pointer() const { return image_; }
  int Width() const { return width_; }
  int Height() const { return height_; }
  /* Bytes between the end of one row of the band and the start of the next. */
  int Skip() const { return skip_; }

  inline byte Pixel(int x, int y) const;
  inline word FieldCounter() const;
  inline byte ColorFrequency(OCdtChannel chan) const;
  longword GetTagInfo();

 private:
  byte* image_;
  int width_;
  int height_;
  int skip_;
};

byte OFbkImage::Pixel(int x, int y) const { return *(image_ + (width_ + skip_) * y + x); }

/* The tag's field counter, little-endian in its first two bytes. */
word OFbkImage::FieldCounter() const {
  const byte* tag = image_ + (width_ + skip_) * (height_ - 1);
  return ((word)tag[1] << 8) | (word)tag[0];
}

/* The tag's pixel count of one colour detection channel: channels 0-3 are in bytes
 * 8-11, channels 4-7 in bytes 4-7; 0 for anything else. */
byte OFbkImage::ColorFrequency(OCdtChannel chan) const {
  const byte* tag = image_ + (width_ + skip_) * (height_ - 1);
  switch (chan) {
    case ocdtCHANNEL0: return tag[8];
    case ocdtCHANNEL1: return tag[9];
    case ocdtCHANNEL2: return tag[10];
    case ocdtCHANNEL3: return tag[11];
    case ocdtCHANNEL4: return tag[4];
    case ocdtCHANNEL5: return tag[5];
    case ocdtCHANNEL6: return tag[6];
    case ocdtCHANNEL7: return tag[7];
    default: return 0;
  }
}

#endif
