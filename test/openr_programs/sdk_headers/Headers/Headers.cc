#include "Headers.h"

#include <DNSEndpointMsg.h>
#include <OPENR/OCalendarTime.h>
#include <OPENR/ODataArchive.h>
#include <OPENR/ODebug.h>
#include <OPENR/OList.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <ObjectEntryTable.h>
#include <stdio.h>
#include <string.h>

namespace {
typedef OList<int, 4> Four;

// "3 1 2" : the list front to back.
void Describe(Four& list, char* out, int size) {
  out[0] = '\0';
  for (Four::Iterator i = list.Begin(), end = list.End(); i != end; ++i) {
    char one[16];
    snprintf(one, sizeof(one), "%s%d", out[0] ? "," : "", *i);
    strncat(out, one, size - strlen(out) - 1);
  }
}
}  // namespace

OStatus Headers::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  return oSUCCESS;
}

void Headers::UseList() {
  Four list;
  char text[64];
  list.PushBack(1);
  list.PushBack(2);
  list.PushFront(3);
  Describe(list, text, sizeof(text));
  OSYSPRINT(("HEADERS list %s size %d max %d\n", text, list.GetSize(), list.GetMaxSize()));
  Four::Iterator second = list.Begin();
  ++second;
  list.Insert(second, 9);  // before 1
  const OTLStatus full = list.PushBack(5);
  Describe(list, text, sizeof(text));
  OSYSPRINT(("HEADERS list_inserted %s overflow %d\n", text, full == otlOVERFLOW ? 1 : 0));
  Four::Iterator nine = list.Begin();
  ++nine;
  list.Erase(nine);
  list.PopFront();
  list.PopBack();
  Four copy(list);
  Describe(copy, text, sizeof(text));
  OSYSPRINT(("HEADERS list_erased %s front %d back %d\n", text, copy.Front(), copy.Back()));
  copy.PopBack();
  const OTLStatus empty = copy.PopBack();
  OSYSPRINT(("HEADERS list_empty size %d underflow %d\n", copy.GetSize(), empty == otlUNDERFLOW ? 1 : 0));
}

void Headers::UseCalendar() {
  // 2004-05-06 07:08:09 UTC, seen in Tokyo (+9).
  const time_t clock = 1083827289;
  OCalendarTime tokyo(clock, 9);
  char text[40];
  tokyo.RFC2822(text);
  OSYSPRINT(("HEADERS calendar_rfc2822 %s\n", text));
  OSYSPRINT(("HEADERS calendar year %d month %d day %d hour %d dow %d proper %d\n", tokyo.year_, tokyo.month_,
             tokyo.day_, tokyo.hour_, tokyo.dow_, tokyo.ProperDate() ? 1 : 0));
  time_t back = 0;
  sbyte zone = 0;
  tokyo.GetTime(&back, &zone);
  OSYSPRINT(("HEADERS calendar_back %ld zone %d\n", (long)back, (int)zone));
  OCalendarTime leap = tokyo;
  leap.year_ = 4;  // 2004
  leap.month_ = 2;
  leap.day_ = 29;
  leap.CorrectDayOfTheWeek();
  const int leapDow = leap.dow_;
  leap.day_ = 30;
  OSYSPRINT(("HEADERS calendar_leap dow %d feb30_proper %d later %d\n", leapDow, leap.ProperDate() ? 1 : 0,
             tokyo > OCalendarTime(clock - 1, 0) ? 1 : 0));
}

void Headers::UseArchive() {
  ODataArchiveID oda;
  char path[] = "/MS/OPEN-R/MW/DATA/P/TEST.ODA";
  if (ODataArchive::Load(path, &oda) != oSUCCESS) {
    OSYSPRINT(("HEADERS error ODataArchive::Load %s\n", path));
    return;
  }
  char hello[] = "hello";
  char walk[] = "walk";
  const int wave = ODataArchive::Find(oda, odamagicOSND, hello);
  const int motion = ODataArchive::Find(oda, walk);
  const int none = ODataArchive::Find(oda, odamagicWAVE, walk);
  OSYSPRINT(("HEADERS archive files %d hello %d walk %d wave_walk %d\n", ODataArchive::GetNumFiles(oda), wave,
             motion, none));
  if (wave < 0 || motion < 0) return;
  const int size = ODataArchive::GetSize(oda, motion);
  char data[64];
  memcpy(data, ODataArchive::GetData(oda, motion), size < 63 ? size : 63);
  data[size < 63 ? size : 63] = '\0';
  OSYSPRINT(("HEADERS archive walk_data %s size %d magic_omtn %d name %s\n", data, size,
             ODataArchive::GetMagic(oda, motion) == odamagicOMTN ? 1 : 0,
             ODataArchive::GetName(oda, motion)));
  byte changed[] = "MOTION-BYTES";
  ODataArchive::SetData(oda, motion, changed);
  char out[] = "/MS/OPEN-R/MW/DATA/P/SAVED.ODA";
  const OStatus saved = ODataArchive::Save(oda, out);
  ODataArchive::Delete(oda);
  OSYSPRINT(("HEADERS archive saved %d deleted_files %d\n", saved == oSUCCESS ? 1 : 0,
             ODataArchive::GetNumFiles(oda)));
}

void Headers::UseDebug() {
  PRINTF(("HEADERS_PRINTF %d\n", 7));
  DPRINTF(("HEADERS_DPRINTF only with OPENR_DEBUG\n"));
  ODEBUG(printf("HEADERS_ODEBUG only with OPENR_DEBUG\n"));
  fflush(stdout);
  antModuleRef dns;
  DNSEndpointGetHostByNameMsg lookup(dns, "aibo.example");
  DNSEndpointGetHostByNameMsg copy(lookup);
  OSYSPRINT(("HEADERS dns name %s error_fail %d operations %d\n", copy.name, copy.error == DNS_FAIL ? 1 : 0,
             DNSENDPOINT_OPERATION_NUM));
  ObjectEntry undefined = {UNDEF, ENTRY_UNDEF};
  OSYSPRINT(("HEADERS entry_undef %d\n", undefined.entry != 0 ? 1 : 0));
}

OStatus Headers::DoStart(const OSystemEvent&) {
  UseList();
  UseCalendar();
  UseArchive();
  UseDebug();
  OSYSPRINT(("HEADERS done\n"));
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Headers::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Headers::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}
