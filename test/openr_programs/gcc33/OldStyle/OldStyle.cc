#include "OldStyle.h"

#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <string>

OldStyle::OldStyle() { frames_.count = 0; }

OStatus OldStyle::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  return oSUCCESS;
}

// The stick's file through C stdio, parsed with sscanf into a buffer from malloc.
void OldStyle::ReadStick() {
  FILE* file = fopen("/MS/OPEN-R/MW/DATA/P/GCC33.TXT", "r");
  if (file == 0) {
    OSYSPRINT(("GCC33 error fopen /MS/OPEN-R/MW/DATA/P/GCC33.TXT\n"));
    return;
  }
  char line[128];
  char* first = (char*)malloc(sizeof(line));
  int number = 0;
  char word[32];
  if (fgets(line, sizeof(line), file) != 0) {
    memcpy(first, line, strlen(line) + 1);
    first[strcspn(first, "\n")] = '\0';
  } else {
    first[0] = '\0';
  }
  if (fgets(line, sizeof(line), file) == 0 || sscanf(line, "%d %31s", &number, word) != 2) {
    OSYSPRINT(("GCC33 error the file's second line is not a number and a word\n"));
    number = -1;
    word[0] = '\0';
  }
  fclose(file);
  words_ = first;
  free(first);
  OSYSPRINT(("GCC33 file_first_line %s\n", words_.c_str()));
  OSYSPRINT(("GCC33 sscanf_number %d sscanf_word %s length %d\n", number, word, (int)strlen(word)));
}

OStatus OldStyle::DoStart(const OSystemEvent&) {
  ReadStick();
  printf("OLDSTYLE printf reached standard output\n");
  fflush(stdout);
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus OldStyle::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus OldStyle::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void OldStyle::NotifySensor(const ONotifyEvent& event) {
  const int n = frames_.Tick();
  if (n == 10) OSYSPRINT(("GCC33 sensor_frames %d\n", n));
  observer[event.ObsIndex()]->AssertReady();
}
