// The note Talker sends to Listener: both objects are built with this header.
#ifndef TalkNote_h_DEFINED
#define TalkNote_h_DEFINED

struct TalkNote {
  int seq;
  unsigned sentMs;
  char text[24];
};

#endif  // TalkNote_h_DEFINED
