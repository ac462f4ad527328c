#include "Probe.h"

#include <OPENR/OPENRAPI.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/core_macro.h>

Probe::Probe()
    : speaker_readies(0),
      speaker_ready_frame(-1),
      mic_notifies(0),
      mic_bytes(0),
      mic_rate(0),
      mic_channels(0),
      move_readies(0),
      lights_readies(0),
      sensor_notifies(0),
      ir_frame_number(0),
      images(0),
      layers(0),
      power_notifies(0),
      observe_power(false),
      frames_now(0) {
  for (int i = 0; i < kRegions; ++i) move[i] = lights[i] = 0;
  sound[0] = sound[1] = 0;
}

OStatus Probe::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/p1-Sensor:p1", &ir_id[0]);
  OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/p2-Sensor:p2", &ir_id[1]);
  for (int i = 0; i < 2; ++i) {
    MemoryRegionID id;
    OSoundVectorData* vector = 0;
    OPENR::NewSoundVectorData(1, kSoundBytes, &id, &vector);
    vector->SetNumData(1);
    sound[i] = new RCRegion(vector->vectorInfo.memRegionID, vector->vectorInfo.offset, vector,
                            vector->vectorInfo.totalSize);
  }
  for (int i = 0; i < kRegions; ++i) {
    MemoryRegionID id;
    OCommandVectorData* vector = 0;
    OPENR::NewCommandVectorData(2, &id, &vector);
    move[i] = new RCRegion(vector->vectorInfo.memRegionID, vector->vectorInfo.offset, vector,
                           vector->vectorInfo.totalSize);
    OPENR::NewCommandVectorData(2, &id, &vector);
    lights[i] = new RCRegion(vector->vectorInfo.memRegionID, vector->vectorInfo.offset, vector,
                             vector->vectorInfo.totalSize);
  }
  return oSUCCESS;
}

OStatus Probe::DoStart(const OSystemEvent&) {
  if (observe_power) {
    OServiceEntry entry(myOID_, Extra_Entry[entryPowerChanged]);
    OPENR::ObservePowerStatus(power_watch, entry);
  }
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Probe::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Probe::DoDestroy(const OSystemEvent&) {
  for (int i = 0; i < kRegions; ++i) {
    if (move[i] != 0) move[i]->RemoveReference();
    if (lights[i] != 0) lights[i]->RemoveReference();
  }
  for (int i = 0; i < 2; ++i) {
    if (sound[i] != 0) sound[i]->RemoveReference();
  }
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void Probe::send_move(int first, int count) {
  for (int i = first; i < first + count; ++i) subject[sbjMove]->SetData(move[i]);
  subject[sbjMove]->NotifyObservers();
}

void Probe::send_lights(int i) {
  subject[sbjLights]->SetData(lights[i]);
  subject[sbjLights]->NotifyObservers();
}

void Probe::send_sound(int i) {
  subject[sbjSpeaker]->SetData(sound[i]);
  subject[sbjSpeaker]->NotifyObservers();
}

void Probe::ReadySpeaker(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  ++speaker_readies;
  speaker_ready_frame = frames_now != 0 ? frames_now() : -1;
}

void Probe::NotifyMic(const ONotifyEvent& event) {
  OSoundVectorData* vector = reinterpret_cast<OSoundVectorData*>(const_cast<void*>(event.Data(0)));
  ++mic_notifies;
  mic_bytes = vector->GetInfo(0)->dataSize;
  mic_rate = vector->GetInfo(0)->samplingRate;
  mic_channels = vector->GetInfo(0)->channel;
  observer[event.ObsIndex()]->AssertReady();
}

void Probe::ReadyMove(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  if (move_readies < kMaxReadies) move_ready_frame[move_readies] = frames_now != 0 ? frames_now() : -1;
  ++move_readies;
}

void Probe::ReadyLights(const OReadyEvent& event) {
  if (event.IsAssert()) ++lights_readies;
}

void Probe::NotifySensor(const ONotifyEvent& event) {
  ++sensor_notifies;
  OSensorFrameVectorData* vector =
      reinterpret_cast<OSensorFrameVectorData*>(const_cast<void*>(event.Data(0)));
  for (int i = 0; i < static_cast<int>(vector->vectorInfo.numData); ++i) {
    for (int s = 0; s < 2; ++s) {
      if (vector->GetInfo(i)->primitiveID != ir_id[s]) continue;
      ir_frame_number = vector->GetInfo(i)->frameNumber;
      for (int k = 0; k < 4; ++k) {
        ir_value[s][k] = vector->GetData(i)->frame[k].value;
        ir_signal[s][k] = vector->GetData(i)->frame[k].signal;
      }
    }
  }
  observer[event.ObsIndex()]->AssertReady();
}

void Probe::NotifyImage(const ONotifyEvent& event) {
  OFbkImageVectorData* vector = reinterpret_cast<OFbkImageVectorData*>(const_cast<void*>(event.Data(0)));
  ++images;
  layers = static_cast<int>(vector->vectorInfo.numData);
  for (int l = 0; l < layers && l < 4; ++l) {
    OFbkImageInfo* info = vector->GetInfo(l);
    byte* data = vector->GetData(l);
    const OFbkImage image(info, data, l == ofbkimageLAYER_C ? ofbkimageBAND_CDT : ofbkimageBAND_Y);
    Layer& out = layer[l];
    out.type = info->type;
    out.width = image.Width();
    out.height = image.Height();
    out.skip = image.Skip();
    out.valid = image.IsValid();
    out.field_counter = image.IsValid() ? image.FieldCounter() : 0;
    out.first_pixel = image.IsValid() ? image.Pixel(0, 0) : 0;
    out.last_pixel_row = image.IsValid() ? image.Pixel(image.Width() - 1, image.Height() - 2) : 0;
    out.tag_byte2 = image.IsValid() ? image.Pixel(2, image.Height() - 1) : 0;
    const OFbkImage hh(info, data, ofbkimageBAND_Y_HH);
    out.hpf_band_valid = hh.IsValid();
  }
  observer[event.ObsIndex()]->AssertReady();
}

void Probe::PowerChanged(void* message) {
  const OPowerStatusMessage* m = static_cast<const OPowerStatusMessage*>(message);
  if (power_notifies < kMaxPower) power[power_notifies] = m->powerStatus;
  ++power_notifies;
}
