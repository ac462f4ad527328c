# limp: a joint whose gain is disabled goes limp and comes back when it is enabled.
#   make OPENRSDK_ROOT=/usr/local/OPEN_R_SDK          build every component
#   make install OPENRSDK_ROOT=...                     put the objects on MS/ (the memory-stick tree)
COMPONENTS = LimpNeck
INSTALLDIR = $(shell pwd)/MS
TARGETS    = all install clean

.PHONY: $(TARGETS)

$(TARGETS):
	for dir in $(COMPONENTS); do \
		(cd $$dir && $(MAKE) INSTALLDIR=$(INSTALLDIR) $@) || exit 1; \
	done
