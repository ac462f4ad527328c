# Sweep16 for the ERS-7, built with the OPEN-R SDK (or klopfdog's host SDK:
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

all: sweep16.bin

Sweep16Stub.cc Sweep16Stub.h def.h entry.h: stub.cfg
	$(STUBGEN) stub.cfg

Sweep16.o: Sweep16.cc Sweep16.h Sweep16Stub.h def.h entry.h

%.o: %.cc
	$(CXX) $(CXXFLAGS) -o $@ -c $<

sweep16.bin: Sweep16Stub.o Sweep16.o sweep16.ocf
	$(MKBIN) $(MKBINFLAGS) -o $@ $^ $(LIBS)
	$(STRIP) $@

install: sweep16.bin
	mkdir -p $(INSTALLDIR)/OPEN-R/MW/OBJS
	gzip -c sweep16.bin > $(INSTALLDIR)/OPEN-R/MW/OBJS/SWEEP16.BIN

clean:
	rm -f *.o *.bin *.elf *.snap.cc Sweep16Stub.h Sweep16Stub.cc def.h entry.h

.PHONY: all install clean
