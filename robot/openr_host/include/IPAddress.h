/* klopfdog's host OPEN-R SDK: <IPAddress.h>, an IPv4 address (host byte order:
 * 127.0.0.1 is 0x7f000001) and a port. */
#ifndef _IPAddress_h_DEFINED
#define _IPAddress_h_DEFINED

#include <Internet.h>
#include <antIOStream.h>
#include <antTypes.h>

struct IPAddress {
  IPAddress() : address(0) {}
  IPAddress(const IPAddress& _address) : address(_address.address) {}
  IPAddress(uint32 _address) : address(_address) {}
  IPAddress(int _address) : address((uint32)_address) {}
  IPAddress(byte _b1, byte _b2, byte _b3, byte _b4);
  IPAddress(const char* str); /* dotted quad */

  boolean operator==(const IPAddress& _ip) const { return address == _ip.address; }
  boolean operator!=(const IPAddress& _ip) const { return address != _ip.address; }

  boolean operator<(const IPAddress& _ip) const { return address < _ip.address; }
  boolean operator<(const uint32 _address) const { return address < _address; }

  IPAddress operator&(const IPAddress& _ip) const { return IPAddress(address & _ip.address); }
  IPAddress operator^(const IPAddress& _ip) const { return IPAddress(address ^ _ip.address); }

  boolean InMulticast() const;
  boolean InBroadcast() const;
  boolean InLoop() const;
  boolean AllHostsGroup() const { return address == 0xe0000001; }

  uint32 Address() const { return address; }
  /* Writes the dotted quad into a buffer of at least 16 bytes and returns it. */
  char* GetAsString(char*) const;

  OSTREAM& print(OSTREAM& os) const;

 private:
  char* intToAscii(char* buffer, int number, bool first = true) const;

  uint32 address;
};

typedef uint16 Port;

extern const IPAddress IP_ADDR_ANY;
extern const IPAddress IP_ADDR_BROADCAST;
#define IP_PORT_ANY 0

inline OSTREAM& operator<<(OSTREAM& os, const IPAddress& addr) { return addr.print(os); }

inline boolean IPAddress::InMulticast() const { return (address & 0xf0000000) == 0xe0000000; }
inline boolean IPAddress::InBroadcast() const { return address == 0xffffffff; }
inline boolean IPAddress::InLoop() const { return (address & 0xff000000) == 0x7f000000; }

#endif
