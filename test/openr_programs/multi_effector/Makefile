# multi_effector: two objects, each with its own subject on OVirtualRobotComm's Effector, command different joints.
#   make OPENRSDK_ROOT=/usr/local/OPEN_R_SDK          build every component
#   make install OPENRSDK_ROOT=...                     put the objects on MS/ (the memory-stick tree)
COMPONENTS = HeadNod TailWag
INSTALLDIR = $(shell pwd)/MS
TARGETS    = all install clean

.PHONY: $(TARGETS)

$(TARGETS):
	for dir in $(COMPONENTS); do \
		(cd $$dir && $(MAKE) INSTALLDIR=$(INSTALLDIR) $@) || exit 1; \
	done
