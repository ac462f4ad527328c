/* What stubgen2 writes into an object's entry.h, for headers_cxx98.cc: OPENR/core_macro.h
 * includes "entry.h". One subject and one observer, as a stub would number them. */
#ifndef KLOPFDOG_HEADERS_CXX98_ENTRY_H
#define KLOPFDOG_HEADERS_CXX98_ENTRY_H

#include <Types.h>

static const Selector Entry_Control[] = {4};
static const Selector Entry_Ready[] = {5};
static const Selector Entry_Connect[] = {6};
static const Selector Entry_Notify[] = {7};

#endif
