# Headers for the ERS-7, built with the OPEN-R SDK (or klopfdog's host SDK:
# make OPENRSDK_ROOT=.../openr-host-sdk).
OPENRSDK_ROOT ?= /usr/local/OPEN_R_SDK
INSTALLDIR    ?= ../MS
CXX        = $(OPENRSDK_ROOT)/bin/mipsel-linux-g++
STRIP      = $(OPENRSDK_ROOT)/bin/mipsel-linux-strip
STUBGEN    = $(OPENRSDK_ROOT)/OPEN_R/bin/stubgen2
MKBIN      = $(OPENRSDK_ROOT)/OPEN_R/bin/mkbin
MKBINFLAGS = -p $(OPENRSDK_ROOT)
LIBS       = -L$(OPENRSDK_ROOT)/OPEN_R/lib -lObjectComm -lOPENR
CXXFLAGS   = -O2 -g -Wall -I. -I$(OPENRSDK_ROOT)/OPEN_R/include/R4000 -I$(OPENRSDK_ROOT)/OPEN_R/include

all: headers.bin

HeadersStub.cc HeadersStub.h def.h entry.h: stub.cfg
	$(STUBGEN) stub.cfg

Headers.o: Headers.cc Headers.h HeadersStub.h def.h entry.h

%.o: %.cc
	$(CXX) $(CXXFLAGS) -o $@ -c $<

headers.bin: HeadersStub.o Headers.o headers.ocf
	$(MKBIN) $(MKBINFLAGS) -o $@ $^ $(LIBS)
	$(STRIP) $@

install: headers.bin
	mkdir -p $(INSTALLDIR)/OPEN-R/MW/OBJS
	gzip -c headers.bin > $(INSTALLDIR)/OPEN-R/MW/OBJS/HEADERS.BIN

clean:
	rm -f *.o *.bin *.elf *.snap.cc HeadersStub.h HeadersStub.cc def.h entry.h

.PHONY: all install clean
