/* Host stand-in for the ANT stack's environment messages: create an endpoint and a
 * shared buffer for its data. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_ANTENVINTERNALMSG_H
#define KLOPFDOG_OPENR_HOST_ANTENVINTERNALMSG_H

#include <antEnvMsg.h>

/* Operations on the stack itself (dstModule invalid). */
enum { antEnv_Operation_CreateEndpoint = 1001, antEnv_Operation_CreateSharedBuffer = 1002 };

class antSharedBuffer {
 public:
  antSharedBuffer() : address_(0), size_(0), mapped_(false) {}
  antError Map() {
    mapped_ = address_ != 0;
    return mapped_ ? ANT_SUCCESS : ANT_FAIL;
  }
  antError UnMap() {
    mapped_ = false;
    return ANT_SUCCESS;
  }
  void* GetAddress() const { return mapped_ ? address_ : 0; }
  uint32 GetSize() const { return size_; }
  void HostAssign(void* address, uint32 size) {
    address_ = address;
    size_ = size;
  }

 private:
  void* address_;
  uint32 size_;
  bool mapped_;
};

struct antEnvCreateEndpointMsg : public antEnvMsg {
  int32 protocol;
  int32 poolSize;
  antError error;
  antModuleRef moduleRef;

  antEnvCreateEndpointMsg(int32 p, int32 pool = 0)
      : antEnvMsg(antModuleRef(), antEnv_Operation_CreateEndpoint),
        protocol(p),
        poolSize(pool),
        error(ANT_FAIL) {}
};

struct antEnvCreateSharedBufferMsg : public antEnvMsg {
  uint32 size;
  antError error;
  antSharedBuffer buffer;

  explicit antEnvCreateSharedBufferMsg(uint32 s)
      : antEnvMsg(antModuleRef(), antEnv_Operation_CreateSharedBuffer), size(s), error(ANT_FAIL) {}
};

#endif
