# camera_bands: layers H and M of the camera, band by band, through OFbkImage.
#   make OPENRSDK_ROOT=/usr/local/OPEN_R_SDK          build every component
#   make install OPENRSDK_ROOT=...                     put the objects on MS/ (the memory-stick tree)
COMPONENTS = BandStats
INSTALLDIR = $(shell pwd)/MS
TARGETS    = all install clean

.PHONY: $(TARGETS)

$(TARGETS):
	for dir in $(COMPONENTS); do \
		(cd $$dir && $(MAKE) INSTALLDIR=$(INSTALLDIR) $@) || exit 1; \
	done
