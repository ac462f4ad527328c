// Forced into every compilation by the host SDK's bin/mipsel-linux-g++ (-include): the C
// library declarations that Sony's gcc 3.3 brought in through its C++ headers. With gcc 3.3,
// <iostream>, <string> and the other libstdc++ headers included <stdlib.h>, <stdio.h> and
// <string.h> on the way, so OPEN-R programs call malloc, free, printf, fopen, sscanf, memcpy
// or strcmp having included only C++ headers; Debian's g++ headers no longer do. Nothing here
// is klopfdog's own: robot/openr's objects include what they use (m32.robot_sources compiles
// them without this header).
#ifndef OPENR_HOST_GCC33_H_DEFINED
#define OPENR_HOST_GCC33_H_DEFINED

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#endif  // OPENR_HOST_GCC33_H_DEFINED
