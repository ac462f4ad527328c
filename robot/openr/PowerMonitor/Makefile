# PowerMonitor for the ERS-7, built with the OPEN-R SDK (or klopfdog's host SDK:
# make OPENRSDK_ROOT=.../openr-host-sdk).
OPENRSDK_ROOT ?= /usr/local/OPEN_R_SDK
INSTALLDIR    ?= ../MS
CXX        = $(OPENRSDK_ROOT)/bin/mipsel-linux-g++
STRIP      = $(OPENRSDK_ROOT)/bin/mipsel-linux-strip
STUBGEN    = $(OPENRSDK_ROOT)/OPEN_R/bin/stubgen2
MKBIN      = $(OPENRSDK_ROOT)/OPEN_R/bin/mkbin
MKBINFLAGS = -p $(OPENRSDK_ROOT)
LIBS       = -L$(OPENRSDK_ROOT)/OPEN_R/lib -lObjectComm -lOPENR
# -pedantic -Werror: klopfdog's own code stays strict; what the host SDK's compiler relaxes
# for other programs (-fpermissive) is an error here again (docs/openr.md).
CXXFLAGS   = -O2 -g -Wall -pedantic -Werror -I. -I$(OPENRSDK_ROOT)/OPEN_R/include/R4000 -I$(OPENRSDK_ROOT)/OPEN_R/include

all: powerMonitor.bin

PowerMonitorStub.cc PowerMonitorStub.h def.h entry.h: stub.cfg
	$(STUBGEN) $<

PowerMonitor.o: PowerMonitor.cc PowerMonitor.h PowerMonitorStub.h def.h entry.h

%.o: %.cc
	$(CXX) $(CXXFLAGS) -o $@ -c $<

powerMonitor.bin: PowerMonitorStub.o PowerMonitor.o powerMonitor.ocf
	$(MKBIN) $(MKBINFLAGS) -o $@ $^ $(LIBS)
	$(STRIP) $@

install: powerMonitor.bin
	mkdir -p $(INSTALLDIR)/OPEN-R/MW/OBJS
	gzip -c powerMonitor.bin > $(INSTALLDIR)/OPEN-R/MW/OBJS/POWERMON.BIN

clean:
	rm -f *.o *.bin *.elf *.snap.cc PowerMonitorStub.h PowerMonitorStub.cc def.h entry.h

.PHONY: all install clean
