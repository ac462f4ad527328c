// klopfdog test program: the camera's layers and bands. BandStats observes
// OVirtualRobotComm's FbkImageSensor and, on a few frames, prints each band of
// layers H and M through OFbkImage: its size, the mean, least and greatest pixel
// (the tag row, the layer's last, left out) and the tag row's field counter.
#ifndef BandStats_h_DEFINED
#define BandStats_h_DEFINED

#include <OPENR/ODataFormats.h>
#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include "def.h"

class BandStats : public OObject {
 public:
  BandStats();
  virtual ~BandStats() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void NotifyImage(const ONotifyEvent& event);

 private:
  void PrintLayer(OFbkImageVectorData* vec, OFbkImageLayer layer, const char* name);

  int frames_;
  unsigned firstMs_;
};

#endif  // BandStats_h_DEFINED
