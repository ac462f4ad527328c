#include "BandStats.h"

#include <MCOOP.h>
#include <OPENR/OFbkImage.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>

namespace {
unsigned NowMs() {
  SystemTime now;
  GetSystemTime(&now);
  return (unsigned)(now.seconds * 1000 + now.useconds / 1000);
}

struct BandName {
  OFbkImageBand band;
  const char* name;
};
const BandName kBands[] = {
    {ofbkimageBAND_Y, "Y"},       {ofbkimageBAND_Cr, "Cr"},     {ofbkimageBAND_Cb, "Cb"},
    {ofbkimageBAND_Y_LH, "Y_LH"}, {ofbkimageBAND_Y_HL, "Y_HL"}, {ofbkimageBAND_Y_HH, "Y_HH"},
};
const int kBandCount = sizeof(kBands) / sizeof(kBands[0]);
}  // namespace

BandStats::BandStats() : frames_(0), firstMs_(0) {}

OStatus BandStats::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  return oSUCCESS;
}

OStatus BandStats::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus BandStats::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus BandStats::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void BandStats::PrintLayer(OFbkImageVectorData* vec, OFbkImageLayer layer, const char* name) {
  OFbkImageInfo* info = vec->GetInfo(layer);
  byte* data = vec->GetData(layer);
  // Layer H carries the three high-frequency Y bands as well; the others only Y, Cr, Cb.
  const int bands = layer == ofbkimageLAYER_H ? kBandCount : 3;
  for (int b = 0; b < bands; ++b) {
    OFbkImage image(info, data, kBands[b].band);
    if (!image.IsValid()) {
      OSYSPRINT(("CAM frame %d layer %s band %s invalid\n", frames_, name, kBands[b].name));
      continue;
    }
    long sum = 0;
    int least = 255, greatest = 0;
    const int rows = image.Height() - 1;  // the last row is the tag row
    for (int y = 0; y < rows; ++y) {
      for (int x = 0; x < image.Width(); ++x) {
        const int p = image.Pixel(x, y);
        sum += p;
        if (p < least) least = p;
        if (p > greatest) greatest = p;
      }
    }
    const long count = (long)rows * image.Width();
    OSYSPRINT(
        ("CAM frame %d layer %s band %s width %d height %d skip %d mean %.2f min %d max %d field %u"
         " info_frame %u\n",
         frames_, name, kBands[b].name, image.Width(), image.Height(), image.Skip(),
         count > 0 ? (double)sum / (double)count : -1.0, least, greatest, (unsigned)image.FieldCounter(),
         (unsigned)info->frameNumber));
  }
}

void BandStats::NotifyImage(const ONotifyEvent& event) {
  OFbkImageVectorData* vec = (OFbkImageVectorData*)event.Data(0);
  if (frames_ == 0) firstMs_ = NowMs();
  if (frames_ < 3 || frames_ % 10 == 0) {
    OSYSPRINT(("CAM frame %d layers %d ms %u\n", frames_, (int)vec->vectorInfo.numData, NowMs() - firstMs_));
    PrintLayer(vec, ofbkimageLAYER_H, "H");
    PrintLayer(vec, ofbkimageLAYER_M, "M");
  }
  ++frames_;
  observer[event.ObsIndex()]->AssertReady(event.SenderID());
}
