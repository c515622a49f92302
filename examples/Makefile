# The examples, built against an installed ogive through pkg-config alone:
#   make -C /usr/share/doc/ogive/examples            (or this directory of the source tree)
#   make -f path/to/examples/Makefile                (from another directory: the programs land there)
# PKG_CONFIG_PATH (and PKG_CONFIG_SYSROOT_DIR for a staged install) say where ogive is.
# firmware, controller and first-flight need only the core (ogive-core.pc); host-fly the host library;
# hil-board nothing of ogive (it is flown by `ogive hil`).
SRC := $(dir $(lastword $(MAKEFILE_LIST)))
vpath %.c $(SRC)
CC ?= cc
CFLAGS ?= -O2 -g
WARN = -std=c99 -pedantic -Wall -Wextra -Werror
PKG_CONFIG ?= pkg-config
CORE_CFLAGS = $(shell $(PKG_CONFIG) --cflags ogive-core)
CORE_LIBS = $(shell $(PKG_CONFIG) --libs ogive-core)
HOST_CFLAGS = $(shell $(PKG_CONFIG) --cflags ogive)
HOST_LIBS = $(shell $(PKG_CONFIG) --libs ogive)

CORE_PROGRAMS = first-flight firmware controller
HOST_PROGRAMS = host-fly
# the board's side of hardware in the loop: no ogive at all, the protocol's framing written out
BOARD_PROGRAMS = hil-board

all: $(CORE_PROGRAMS) $(HOST_PROGRAMS) $(BOARD_PROGRAMS)

$(CORE_PROGRAMS): %: %.c $(SRC)estes-c6.h
	$(CC) $(WARN) $(CFLAGS) -I$(SRC) $(CORE_CFLAGS) $< -o $@ $(CORE_LIBS) $(LDFLAGS)

$(HOST_PROGRAMS): %: %.c
	$(CC) $(WARN) $(CFLAGS) $(HOST_CFLAGS) $< -o $@ $(HOST_LIBS) $(LDFLAGS)

$(BOARD_PROGRAMS): %: %.c
	$(CC) $(WARN) $(CFLAGS) $< -o $@ -lm $(LDFLAGS)

clean:
	rm -f $(CORE_PROGRAMS) $(HOST_PROGRAMS) $(BOARD_PROGRAMS)

.PHONY: all clean
