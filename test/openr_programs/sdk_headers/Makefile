# sdk_headers: the SDK headers beyond the robot's own (OList, OCalendarTime, ODataArchive, ODebug, ObjectEntryTable).
#   make OPENRSDK_ROOT=/usr/local/OPEN_R_SDK          build every component
#   make install OPENRSDK_ROOT=...                     put the objects on MS/ (the memory-stick tree)
COMPONENTS = Headers
INSTALLDIR = $(shell pwd)/MS
TARGETS    = all install clean

.PHONY: $(TARGETS)

$(TARGETS):
	for dir in $(COMPONENTS); do \
		(cd $$dir && $(MAKE) INSTALLDIR=$(INSTALLDIR) $@) || exit 1; \
	done
