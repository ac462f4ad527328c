// The host's loopback sockets for the ANT stack (ant.cpp). Apart from ant.cpp because the
// system's <netinet/in.h> and the SDK's <Internet.h> define the same IPPROTO_ names, so
// the two cannot share a translation unit.
#pragma once

namespace openr_host {

// A non-blocking TCP socket listening on 127.0.0.1:port (0: any free port); the port it
// got in *bound_port. -1 when the port cannot be had.
int open_loopback_listener(int port, int* bound_port);

}  // namespace openr_host
