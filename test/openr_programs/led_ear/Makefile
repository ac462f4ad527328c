# led_ear: the head and face lights (LED2, LED3) and the ears (Joint4), each object on the Effector.
#   make OPENRSDK_ROOT=/usr/local/OPEN_R_SDK          build every component
#   make install OPENRSDK_ROOT=...                     put the objects on MS/ (the memory-stick tree)
COMPONENTS = LedShow EarFlick
INSTALLDIR = $(shell pwd)/MS
TARGETS    = all install clean

.PHONY: $(TARGETS)

$(TARGETS):
	for dir in $(COMPONENTS); do \
		(cd $$dir && $(MAKE) INSTALLDIR=$(INSTALLDIR) $@) || exit 1; \
	done
