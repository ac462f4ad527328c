# KlopfBody, klopfdog's body object for the ERS-7, built the OPEN-R SDK's way: with Sony's
# OPEN-R SDK 1.1.5 for the dog (mipsel-linux gcc 3.3), or with klopfdog's host SDK, which
# the CMake build lays out in build/<preset>/openr-host-sdk, for the simulated ERS-7
# (klopfdog ers7-emulator --memory-stick). docs/deploy-ers7.md has the first use on a dog.
#
#   make OPENRSDK_ROOT=/usr/local/OPEN_R_SDK        # KlopfBody.bin
#   make install INSTALLDIR=/media/MEMSTICK         # its memory stick: OPEN-R/MW/OBJS/KLOPFBDY.BIN
#                                                   # (gzipped) and OPEN-R/MW/CONF, OPEN-R/SYSTEM/CONF
#   make -C BUILDDIR -f $PWD/Makefile ...           # the same, building in BUILDDIR
#
# The stick's other object, klopfdog's power monitor (POWERMON.BIN, pause button and
# shutdown), is a component with its own SDK-style Makefile: all, install and clean recurse
# into $(COMPONENTS), in BUILDDIR/<component> when building out of the source tree.
#
# The stick also needs Sony's system files (OPEN-R/SYSTEM/OBJS) from the SDK's memory-stick
# image, which klopfdog cannot ship; the emulator brings its own system objects.

OPENRSDK_ROOT?=/usr/local/OPEN_R_SDK
SRCDIR:=$(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))
KLOPFDOG?=$(SRCDIR)/../..
INSTALLDIR?=$(SRCDIR)/MS
COMPONENTS=PowerMonitor
CXX=$(OPENRSDK_ROOT)/bin/mipsel-linux-g++
STRIP=$(OPENRSDK_ROOT)/bin/mipsel-linux-strip
MKBIN=$(OPENRSDK_ROOT)/OPEN_R/bin/mkbin
STUBGEN=$(OPENRSDK_ROOT)/OPEN_R/bin/stubgen2
MKBINFLAGS=-p $(OPENRSDK_ROOT)
LIBS=-L$(OPENRSDK_ROOT)/OPEN_R/lib -lObjectComm -lOPENR -lInternet -lantMCOOP
CXXFLAGS= \
	-O2 \
	-g \
	-Wall \
	-pedantic \
	-Werror \
	-MMD \
	-I. \
	-I$(SRCDIR) \
	-I$(KLOPFDOG)/robot/include \
	-I$(KLOPFDOG)/robot/protocol \
	-I$(OPENRSDK_ROOT)/OPEN_R/include/R4000 \
	-I$(OPENRSDK_ROOT)/OPEN_R/include/MCOOP \
	-I$(OPENRSDK_ROOT)/OPEN_R/include

# The object, its link and safety rules, and the motion, action and wire-protocol modules it
# shares with the PC (docs/protocol.md).
OBJS=KlopfBodyStub.o KlopfBody.o link.o link_config.o safety.o ant_link.o \
	motion.o actions.o wire.o sha256.o crc32.o nonce.o
vpath %.cc $(SRCDIR)
vpath %.cpp $(SRCDIR) $(KLOPFDOG)/robot/motion $(KLOPFDOG)/robot/actions $(KLOPFDOG)/robot/protocol
vpath %.cfg $(SRCDIR)
vpath %.ocf $(SRCDIR)

.PHONY: all install clean

all: KlopfBody.bin
	$(call components,all)

# A component builds where this Makefile builds: its sources found through VPATH, its headers
# through CPATH, so an out-of-source build leaves the source tree alone.
define components
	for dir in $(COMPONENTS); do \
		mkdir -p $$dir && \
		CPATH=$(abspath $(SRCDIR))/$$dir $(MAKE) -C $$dir -f $(abspath $(SRCDIR))/$$dir/Makefile \
			VPATH=$(abspath $(SRCDIR))/$$dir OPENRSDK_ROOT=$(abspath $(OPENRSDK_ROOT)) \
			INSTALLDIR=$(abspath $(INSTALLDIR)) $(1) || exit 1; \
	done
endef

%.o: %.cc
	$(CXX) $(CXXFLAGS) -o $@ -c $<

%.o: %.cpp
	$(CXX) $(CXXFLAGS) -o $@ -c $<

KlopfBodyStub.cc: stub.cfg
	$(STUBGEN) $^

def.h entry.h KlopfBodyStub.h: KlopfBodyStub.cc ;

KlopfBodyStub.o KlopfBody.o: def.h entry.h KlopfBodyStub.h

KlopfBody.bin: $(OBJS) KlopfBody.ocf
	$(MKBIN) $(MKBINFLAGS) -o $@ $^ $(LIBS)
	$(STRIP) $@

install: KlopfBody.bin
	$(call components,install)
	mkdir -p $(INSTALLDIR)/OPEN-R/MW/OBJS $(INSTALLDIR)/OPEN-R/MW/CONF $(INSTALLDIR)/OPEN-R/SYSTEM/CONF
	gzip -c KlopfBody.bin > $(INSTALLDIR)/OPEN-R/MW/OBJS/KLOPFBDY.BIN
	for f in MW/CONF/OBJECT.CFG MW/CONF/CONNECT.CFG; do \
		cmp -s $(SRCDIR)/MS/OPEN-R/$$f $(INSTALLDIR)/OPEN-R/$$f || \
		cp $(SRCDIR)/MS/OPEN-R/$$f $(INSTALLDIR)/OPEN-R/$$f || exit 1; \
	done
	# the example network settings, only onto a stick that has none (yours stay)
	[ -f $(INSTALLDIR)/OPEN-R/SYSTEM/CONF/WLANCONF.TXT ] || \
		cp $(SRCDIR)/MS/OPEN-R/SYSTEM/CONF/WLANCONF.TXT $(INSTALLDIR)/OPEN-R/SYSTEM/CONF/

clean:
	$(call components,clean)
	rm -f *.o *.d *.bin *.elf *.snap.cc
	rm -f KlopfBodyStub.h KlopfBodyStub.cc def.h entry.h
	rm -f $(INSTALLDIR)/OPEN-R/MW/OBJS/KLOPFBDY.BIN

-include $(OBJS:.o=.d)
