# OldStyle for the ERS-7, in the form of Sony's sample Makefiles: the SDK's libraries named
# with no -L (mkbin -p finds OPEN_R/lib), every library Sony's samples link, the .ocf in $^.
OPENRSDK_ROOT ?= /usr/local/OPEN_R_SDK
INSTALLDIR    ?= ../MS
CXX        = $(OPENRSDK_ROOT)/bin/mipsel-linux-g++
STRIP      = $(OPENRSDK_ROOT)/bin/mipsel-linux-strip
STUBGEN    = $(OPENRSDK_ROOT)/OPEN_R/bin/stubgen2
MKBIN      = $(OPENRSDK_ROOT)/OPEN_R/bin/mkbin
MKBINFLAGS = -p $(OPENRSDK_ROOT)
LIBS       = -lERA201D1 -lInternet -lantMCOOP -lObjectComm -lOPENR
CXXFLAGS   = -O2 -g -I. -I$(OPENRSDK_ROOT)/OPEN_R/include/R4000 -I$(OPENRSDK_ROOT)/OPEN_R/include

all: oldStyle.bin

OldStyleStub.cc OldStyleStub.h def.h entry.h: stub.cfg
	$(STUBGEN) stub.cfg

OldStyle.o: OldStyle.cc OldStyle.h OldStyleStub.h def.h entry.h

%.o: %.cc
	$(CXX) $(CXXFLAGS) -o $@ -c $<

oldStyle.bin: OldStyleStub.o OldStyle.o oldStyle.ocf
	$(MKBIN) $(MKBINFLAGS) -o $@ $^ $(LIBS)
	$(STRIP) $@

install: oldStyle.bin
	mkdir -p $(INSTALLDIR)/OPEN-R/MW/OBJS
	gzip -c oldStyle.bin > $(INSTALLDIR)/OPEN-R/MW/OBJS/OLDSTYLE.BIN

clean:
	rm -f *.o *.bin OldStyleStub.h OldStyleStub.cc def.h entry.h

.PHONY: all install clean
