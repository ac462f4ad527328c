/* klopfdog's host OPEN-R SDK: <DNSEndpointMsg.h>, the operations of a DNS endpoint of the
 * ANT stack (name servers, the default domain, lookups by name and by address, the
 * addresses and aliases of the last answer). Each is a message sent to the endpoint; the
 * answer carries its error. Declared for programs to compile: the host's ANT stack has no
 * DNS endpoint yet (creating one fails; docs/openr.md). */
#ifndef _DNSEndpointMsg_h_DEFINED
#define _DNSEndpointMsg_h_DEFINED

#include "DNSEndpointErr.h"
#include <IPAddress.h>
#include <antEnvBaseMsg.h>
#include <string.h>
#include <openr_host/ant_msg.h>

#define MAXNS 3      /* name servers */
#define MAXDNAME 100 /* bytes of a name */

#define DNSENDPOINT_OPERATION_NUM 9

enum DNSEndpointOperation {
  DNSEndpoint_Operation_SetServerAddresses = 0,
  DNSEndpoint_Operation_GetServerAddresses = 1,
  DNSEndpoint_Operation_SetDefaultDomainName = 2,
  DNSEndpoint_Operation_GetDefaultDomainName = 3,
  DNSEndpoint_Operation_GetHostByName = 4,
  DNSEndpoint_Operation_GetHostByAddr = 5,
  DNSEndpoint_Operation_GetAddress = 6,
  DNSEndpoint_Operation_GetAlias = 7,
  DNSEndpoint_Operation_Close = 8
};

struct DNSEndpointBaseMsg : public openr_host::ReplyMsg<DNSEndpointError, DNS_FAIL> {
  DNSEndpointBaseMsg() {}
  DNSEndpointBaseMsg(DNSEndpointBaseMsg& _msg) : openr_host::ReplyMsg<DNSEndpointError, DNS_FAIL>(_msg) {}
  DNSEndpointBaseMsg(antModuleRef& _module, DNSEndpointOperation _operation)
      : openr_host::ReplyMsg<DNSEndpointError, DNS_FAIL>(_module, _operation) {}
};

/* Up to MAXNS name servers (nscount of addrList). */
struct DNSEndpointSetServerAddressesMsg : public DNSEndpointBaseMsg {
  int32 nscount;
  IPAddress addrList[MAXNS];

  DNSEndpointSetServerAddressesMsg() : nscount(0) {}
  DNSEndpointSetServerAddressesMsg(DNSEndpointSetServerAddressesMsg& _msg)
      : DNSEndpointBaseMsg(_msg), nscount(_msg.nscount) {
    CopyList(addrList, _msg.addrList, _msg.nscount);
  }
  DNSEndpointSetServerAddressesMsg(antModuleRef& _module, int32 _nscount, IPAddress* _addrList)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_SetServerAddresses), nscount(_nscount) {
    CopyList(addrList, _addrList, _nscount);
  }
  /* The first n (at most MAXNS) addresses of from. */
  static void CopyList(IPAddress* to, const IPAddress* from, int32 n) {
    for (int32 i = 0; i < n && i < MAXNS; ++i) to[i] = from[i];
  }
};

struct DNSEndpointGetServerAddressesMsg : public DNSEndpointBaseMsg {
  int32 nscount;
  IPAddress addrList[MAXNS];

  DNSEndpointGetServerAddressesMsg() : nscount(0) {}
  DNSEndpointGetServerAddressesMsg(DNSEndpointGetServerAddressesMsg& _msg)
      : DNSEndpointBaseMsg(_msg), nscount(_msg.nscount) {
    DNSEndpointSetServerAddressesMsg::CopyList(addrList, _msg.addrList, _msg.nscount);
  }
  DNSEndpointGetServerAddressesMsg(antModuleRef& _module)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_GetServerAddresses), nscount(0) {}
};

struct DNSEndpointSetDefaultDomainNameMsg : public DNSEndpointBaseMsg {
  char name[MAXDNAME];

  DNSEndpointSetDefaultDomainNameMsg() { name[0] = '\0'; }
  DNSEndpointSetDefaultDomainNameMsg(DNSEndpointSetDefaultDomainNameMsg& _msg) : DNSEndpointBaseMsg(_msg) {
    strncpy(name, _msg.name, MAXDNAME);
  }
  DNSEndpointSetDefaultDomainNameMsg(antModuleRef& _module, char* _name)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_SetDefaultDomainName) {
    strncpy(name, _name, MAXDNAME);
  }
};

struct DNSEndpointGetDefaultDomainNameMsg : public DNSEndpointBaseMsg {
  char name[MAXDNAME];

  DNSEndpointGetDefaultDomainNameMsg() { name[0] = '\0'; }
  DNSEndpointGetDefaultDomainNameMsg(DNSEndpointGetDefaultDomainNameMsg& _msg) : DNSEndpointBaseMsg(_msg) {
    strncpy(name, _msg.name, MAXDNAME);
  }
  DNSEndpointGetDefaultDomainNameMsg(antModuleRef& _module)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_GetDefaultDomainName) {
    name[0] = '\0';
  }
};

/* The answer: the server that gave it, the first address, how many addresses and aliases
 * (read them with GetAddress and GetAlias). */
struct DNSEndpointGetHostByNameMsg : public DNSEndpointBaseMsg {
  char name[MAXDNAME];
  IPAddress server_address;
  IPAddress host_address;
  int n_address;
  int n_alias;

  DNSEndpointGetHostByNameMsg() : n_address(0), n_alias(0) { name[0] = '\0'; }
  DNSEndpointGetHostByNameMsg(DNSEndpointGetHostByNameMsg& _msg)
      : DNSEndpointBaseMsg(_msg),
        server_address(_msg.server_address),
        host_address(_msg.host_address),
        n_address(_msg.n_address),
        n_alias(_msg.n_alias) {
    strncpy(name, _msg.name, MAXDNAME);
  }
  DNSEndpointGetHostByNameMsg(antModuleRef& _module, const char* _name)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_GetHostByName), n_address(0), n_alias(0) {
    strncpy(name, _name, MAXDNAME);
  }
};

struct DNSEndpointGetHostByAddrMsg : public DNSEndpointBaseMsg {
  char name[MAXDNAME];
  IPAddress server_address;
  IPAddress host_address;
  int n_address;
  int n_alias;

  DNSEndpointGetHostByAddrMsg() : n_address(0), n_alias(0) { name[0] = '\0'; }
  DNSEndpointGetHostByAddrMsg(DNSEndpointGetHostByAddrMsg& _msg)
      : DNSEndpointBaseMsg(_msg),
        server_address(_msg.server_address),
        host_address(_msg.host_address),
        n_address(_msg.n_address),
        n_alias(_msg.n_alias) {
    strncpy(name, _msg.name, MAXDNAME);
  }
  DNSEndpointGetHostByAddrMsg(antModuleRef& _module, IPAddress _address)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_GetHostByAddr),
        host_address(_address),
        n_address(0),
        n_alias(0) {
    name[0] = '\0';
  }
};

/* The index-th address of the last answer. */
struct DNSEndpointGetAddressMsg : public DNSEndpointBaseMsg {
  int index;
  IPAddress address;

  DNSEndpointGetAddressMsg() : index(0) {}
  DNSEndpointGetAddressMsg(DNSEndpointGetAddressMsg& _msg)
      : DNSEndpointBaseMsg(_msg), index(_msg.index), address(_msg.address) {}
  DNSEndpointGetAddressMsg(antModuleRef& _module, int _index)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_GetAddress), index(_index) {}
};

/* The index-th alias of the last answer. */
struct DNSEndpointGetAliasMsg : public DNSEndpointBaseMsg {
  int index;
  char name[MAXDNAME];

  DNSEndpointGetAliasMsg() : index(0) { name[0] = '\0'; }
  DNSEndpointGetAliasMsg(DNSEndpointGetAliasMsg& _msg) : DNSEndpointBaseMsg(_msg), index(_msg.index) {
    strncpy(name, _msg.name, MAXDNAME);
  }
  DNSEndpointGetAliasMsg(antModuleRef& _module, int _index)
      : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_GetAlias), index(_index) {
    name[0] = '\0';
  }
};

struct DNSEndpointCloseMsg : public DNSEndpointBaseMsg {
  DNSEndpointCloseMsg() {}
  DNSEndpointCloseMsg(DNSEndpointCloseMsg& _msg) : DNSEndpointBaseMsg(_msg) {}
  DNSEndpointCloseMsg(antModuleRef& _module) : DNSEndpointBaseMsg(_module, DNSEndpoint_Operation_Close) {}
};

#endif
