# HeadNod for the ERS-7, built with the OPEN-R SDK (or klopfdog's host SDK:
# make OPENRSDK_ROOT=.../openr-host-sdk).
OPENRSDK_ROOT ?= /usr/local/OPEN_R_SDK
INSTALLDIR    ?= ../MS
CXX        = $(OPENRSDK_ROOT)/bin/mipsel-linux-g++
STRIP      = $(OPENRSDK_ROOT)/bin/mipsel-linux-strip
STUBGEN    = $(OPENRSDK_ROOT)/OPEN_R/bin/stubgen2
MKBIN      = $(OPENRSDK_ROOT)/OPEN_R/bin/mkbin
MKBINFLAGS = -p $(OPENRSDK_ROOT)
LIBS       = -L$(OPENRSDK_ROOT)/OPEN_R/lib -lObjectComm -lOPENR
CXXFLAGS   = -O2 -g -Wall -I. -I../common -I$(OPENRSDK_ROOT)/OPEN_R/include/R4000 -I$(OPENRSDK_ROOT)/OPEN_R/include

all: headNod.bin

HeadNodStub.cc HeadNodStub.h def.h entry.h: stub.cfg
	$(STUBGEN) stub.cfg

HeadNod.o: HeadNod.cc HeadNod.h ../common/JointWave.h HeadNodStub.h def.h entry.h

%.o: %.cc
	$(CXX) $(CXXFLAGS) -o $@ -c $<

headNod.bin: HeadNodStub.o HeadNod.o headNod.ocf
	$(MKBIN) $(MKBINFLAGS) -o $@ $^ $(LIBS)
	$(STRIP) $@

install: headNod.bin
	mkdir -p $(INSTALLDIR)/OPEN-R/MW/OBJS
	gzip -c headNod.bin > $(INSTALLDIR)/OPEN-R/MW/OBJS/HEADNOD.BIN

clean:
	rm -f *.o *.bin *.elf *.snap.cc HeadNodStub.h HeadNodStub.cc def.h entry.h

.PHONY: all install clean
