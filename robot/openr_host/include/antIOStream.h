/* klopfdog's host OPEN-R SDK: <antIOStream.h>, the stream type the ANT stack
 * prints to. gcc's branch of the SDK's header: the standard <iostream>. (The
 * SDK's other branch, for Sony's older compiler, takes <iostream.h> or its own
 * <lstream.h>, which neither exists here nor compiles as C++98; it is left out.) */
#ifndef _ANTIOSTREAM_H_DEFINED_
#define _ANTIOSTREAM_H_DEFINED_

#include <iostream>
/* Sony's gcc 3.3 brought <stdio.h> and <stdlib.h> along with its C++ library headers,
 * and programs written for the SDK call printf or malloc relying on that (the SDK's
 * W3AIBO sample does); today's library does not, so they are included here. */
#include <stdio.h>
#include <stdlib.h>
#define OSTREAM std::ostream
#define COUT std::cout
#define CIN std::cin

#endif
