# libwise: GNU make build. `make help` lists the targets.
.DEFAULT_GOAL := all
.SUFFIXES:
.DELETE_ON_ERROR:

# The version comes from the public header; the soname from its major number.
VERSION_H := include/wise/base.h
MAJOR := $(shell sed -n 's/^\#define WISE_VERSION_MAJOR \([0-9]*\)/\1/p' $(VERSION_H))
MINOR := $(shell sed -n 's/^\#define WISE_VERSION_MINOR \([0-9]*\)/\1/p' $(VERSION_H))
PATCH := $(shell sed -n 's/^\#define WISE_VERSION_PATCH \([0-9]*\)/\1/p' $(VERSION_H))
VERSION := $(MAJOR).$(MINOR).$(PATCH)

PREFIX ?= /usr/local
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
BINDIR ?= $(PREFIX)/bin
DATADIR ?= $(PREFIX)/share
MANDIR ?= $(DATADIR)/man
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
DESTDIR ?=

CC ?= cc
# V=1 shows the full commands
Q := $(if $(V),,@)
HOSTCC ?= $(CC)
BUILD ?= build
OPT ?= -O2 -g
WARN := -Wall -Wextra -Wpedantic -Werror -Wshadow -Wstrict-prototypes -Wmissing-prototypes
# -ffp-contract=off: no fused multiply-adds, so results do not depend on the compiler's choices.
BASE_CFLAGS := -std=c11 $(WARN) -ffp-contract=off -Iinclude -Isrc -I$(BUILD)/gen
SANITIZERS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
SAN_FLAGS := $(if $(SANITIZE),$(SANITIZERS))
ALL_CFLAGS := $(BASE_CFLAGS) $(OPT) $(SAN_FLAGS) $(CFLAGS)
LIB_CFLAGS := $(ALL_CFLAGS) -fPIC -fvisibility=hidden
ALL_LDFLAGS := $(SAN_FLAGS) $(LDFLAGS)

LIB_SRC := $(sort $(wildcard src/core/*.c src/env/*.c src/models/*.c src/analysis/*.c src/io/*.c src/run/*.c))
# The shipped crafts' folders (data/crafts/NAME/, the WiSE-8 first: the default craft), validated
# by tools/embed_crafts with the library's own reader and compiled in; the tool links a first-stage
# archive of everything but them.
CRAFT_DIRS := data/crafts/wise8 $(filter-out data/crafts/wise8,$(sort $(patsubst %/craft.ini,%,$(wildcard data/crafts/*/craft.ini))))
CRAFT_FILES := $(wildcard $(addsuffix /*,$(CRAFT_DIRS)))
EMBED_CRAFTS := $(BUILD)/tools/embed_crafts
GEN_CRAFTS := $(BUILD)/gen/crafts.c
# The shipped scenarios, compiled in as text.
SCENARIOS := $(sort $(wildcard data/scenarios/*.scn))
EMBED := $(BUILD)/tools/embed
GEN_SCN := $(BUILD)/gen/scenarios.c
STAGE1_OBJ := $(LIB_SRC:%.c=$(BUILD)/obj/%.o) $(BUILD)/obj/gen/scenarios.o
LIB_OBJ := $(STAGE1_OBJ) $(BUILD)/obj/gen/crafts.o
STATIC := $(BUILD)/libwise.a
SONAME := libwise.so.$(MAJOR)
SHARED := $(BUILD)/libwise.so.$(VERSION)

TEST_SRC := $(sort $(wildcard tests/test_*.c))
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
BENCH_SRC := $(sort $(wildcard bench/*.c))
BENCH_BIN := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)
EXAMPLES := $(BUILD)/examples/link_and_step $(BUILD)/examples/swap_model
CLI_SRC := $(sort $(wildcard src/cli/*.c))
CLI := $(BUILD)/wise
# The FMU (src/fmu/): its binary links the static library inside, exporting only the fmi2
# functions; the wise program carries that binary (generated into C) and writes the archive.
FMU_RUNTIME_SRC := src/fmu/fmu.c src/fmu/variables.c src/fmu/craft_source.c
FMU_OBJ := $(FMU_RUNTIME_SRC:%.c=$(BUILD)/obj/%.o)
FMU_SO := $(BUILD)/fmu/wise_fmu.so
EMBED_BYTES := $(BUILD)/tools/embed_bytes
GEN_FMU := $(BUILD)/gen/fmu_binary.c
CLI_FMU_SRC := src/fmu/variables.c src/fmu/model_description.c src/fmu/craft_source.c
FMU := $(BUILD)/wise8.fmu

CMOCKA_CFLAGS = $(shell pkg-config --cflags cmocka 2>/dev/null)
CMOCKA_LIBS = $(shell pkg-config --libs cmocka 2>/dev/null)

.PHONY: pip-check docs-check fmu fmu-check fgfs-aircraft-check fgfs-check web-firefox-check steps-check layers-check fuzz fuzz-check locale-check fly-check bench-web wasm web web-build web-node-check web-browser-check asan-check all lib examples check test-run tsan-check crafts-check cli-check examples-check python-check install-python header-check symbols-check install-check abi-check \
        abi-baseline print-pydir bench run hydro-tables hull-report install install-lib install-headers install-pc install-bin install-man install-data uninstall clean \
        help deps-test

all: lib examples $(CLI)

$(CLI): $(CLI_SRC) $(wildcard src/cli/*.h) $(CLI_FMU_SRC) $(wildcard src/fmu/*.h) $(BUILD)/obj/gen/fmu_binary.o $(STATIC)
	@$(if $(V),:,echo "  LINK    $@")
	$(Q)$(CC) $(ALL_CFLAGS) -pthread $(CLI_SRC) $(CLI_FMU_SRC) $(BUILD)/obj/gen/fmu_binary.o -o $@ $(ALL_LDFLAGS) $(STATIC) -lm

$(FMU_SO): $(FMU_OBJ) $(STATIC) src/fmu/fmu.map
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  LINK    $@")
	$(Q)$(CC) -shared -s -Wl,--version-script=src/fmu/fmu.map -Wl,--no-undefined $(ALL_LDFLAGS) -o $@ $(FMU_OBJ) \
	    $(STATIC) -lm

$(EMBED_BYTES): tools/embed_bytes.c
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  HOSTCC  $@")
	$(Q)$(HOSTCC) $(BASE_CFLAGS) -O1 $< -o $@

$(GEN_FMU): $(EMBED_BYTES) $(FMU_SO)
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  GEN     $@ (the FMU's binary)")
	$(Q)$(EMBED_BYTES) $@ wisei_fmu_binary $(FMU_SO)

# The FMU through an importer of our own (tests/fmu_import.c): the archive, the binary's exports,
# the same flights as wise run, instances side by side, saved states, bad calls; and the XML
# against the rules of the standard (tests/check_fmu_xml.py, which must refuse broken ones too).
$(BUILD)/tests/fmu_import: tests/fmu_import.c src/fmu/fmi2.h src/cli/zip.c src/cli/zip.h $(STATIC)
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  LINK    $@")
	$(Q)$(CC) $(ALL_CFLAGS) tests/fmu_import.c src/cli/zip.c -o $@ $(ALL_LDFLAGS) $(STATIC) -ldl -lm

fmu-check: $(FMU) $(BUILD)/tests/fmu_import $(CLI)
	@rm -rf $(BUILD)/fmu-check && mkdir -p $(BUILD)/fmu-check
	@$(PYTHON) tests/check_fmu_xml.py $(FMU) --self-test
	@if command -v unzip >/dev/null 2>&1; then unzip -tq $(FMU) >/dev/null && echo "fmu-check: unzip -t finds no error"; fi
	@./$(BUILD)/tests/fmu_import $(FMU) $(CURDIR)/$(BUILD)/fmu-check $(CURDIR)/$(CLI) > $(BUILD)/fmu-check/import.log 2>&1; \
	  s=$$?; if [ $$s -ne 0 ]; then cat $(BUILD)/fmu-check/import.log; else grep -v '^ok:' $(BUILD)/fmu-check/import.log; fi; exit $$s
	@# a craft folder of one's own (a copy of the WiSE-8 at 3000 kg, cruising at 38 m/s): its FMU carries the folder,
	@# which then moves away
	@d=$(BUILD)/fmu-check/folder; mkdir -p $$d && ./$(CLI) craft new $$d/mycraft >/dev/null && \
	  sed -i 's/^mass = 3200 kg/mass = 3000 kg/; s/^cruise_speed = 40 m\/s/cruise_speed = 38 m\/s/' $$d/mycraft/craft.ini && \
	  grep -q '^mass = 3000 kg' $$d/mycraft/craft.ini && grep -q '^cruise_speed = 38 m/s' $$d/mycraft/craft.ini && \
	  ./$(CLI) fmu --craft $$d/mycraft --out $$d/mycraft.fmu >/dev/null && mv $$d/mycraft $$d/mycraft-moved && \
	  $(PYTHON) tests/check_fmu_xml.py $$d/mycraft.fmu && \
	  if grep -q 'fmu-check/folder/mycraft' $$d/mycraft.fmu; then echo "fmu-check: the FMU names the folder it was made from"; exit 1; fi && \
	  ./$(BUILD)/tests/fmu_import $$d/mycraft.fmu $(CURDIR)/$$d $(CURDIR)/$(CLI) $(CURDIR)/$$d/mycraft-moved $(CURDIR)/$(FMU) \
	    > $$d/import.log 2>&1; \
	  s=$$?; if [ $$s -ne 0 ]; then cat $$d/import.log; else grep -v '^ok:' $$d/import.log; fi; exit $$s

# The WiSE-8 as an FMI 2.0 co-simulation FMU.
fmu: $(FMU)
$(FMU): $(CLI)
	$(Q)./$(CLI) fmu --out $@ --force

lib: $(STATIC) $(BUILD)/libwise.so

$(BUILD)/obj/%.o: %.c
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  CC      $<")
	$(Q)$(CC) $(LIB_CFLAGS) -MMD -MP -c $< -o $@

$(EMBED): tools/embed.c
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  HOSTCC  $@")
	$(Q)$(HOSTCC) $(BASE_CFLAGS) -O1 $< -o $@

$(GEN_SCN): $(EMBED) $(SCENARIOS)
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  GEN     $@ (from data/scenarios/*.scn)")
	$(Q)$(EMBED) $@ wisei_builtin_scenarios $(SCENARIOS)

$(BUILD)/libwise-stage1.a: $(STAGE1_OBJ)
	@rm -f $@
	$(Q)ar rcs $@ $^

$(EMBED_CRAFTS): tools/embed_crafts.c src/io/design_embed.h $(BUILD)/libwise-stage1.a
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  CC      $@")
	$(Q)$(CC) $(ALL_CFLAGS) -D_POSIX_C_SOURCE=200809L -Isrc $< -o $@ $(ALL_LDFLAGS) $(BUILD)/libwise-stage1.a -lm

$(GEN_CRAFTS): $(EMBED_CRAFTS) $(CRAFT_FILES)
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  GEN     $@ (from data/crafts/, each folder read and built once)")
	$(Q)$(EMBED_CRAFTS) $@ $(CRAFT_DIRS)

$(BUILD)/obj/gen/%.o: $(BUILD)/gen/%.c
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  CC      $<")
	$(Q)$(CC) $(LIB_CFLAGS) -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@rm -f $@
	@$(if $(V),:,echo "  AR      $@")
	$(Q)ar rcs $@ $^

$(SHARED): $(LIB_OBJ) src/libwise.map
	@$(if $(V),:,echo "  LINK    $@")
	$(Q)$(CC) -shared -Wl,-soname,$(SONAME) -Wl,--version-script=src/libwise.map -Wl,--no-undefined \
	    $(ALL_LDFLAGS) -o $@ $(LIB_OBJ) -lm

$(BUILD)/libwise.so: $(SHARED)
	$(Q)ln -sf libwise.so.$(VERSION) $(BUILD)/$(SONAME)
	$(Q)ln -sf $(SONAME) $@

$(BUILD)/examples/%: examples/%.c $(STATIC)
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  LINK    $@")
	$(Q)$(CC) $(ALL_CFLAGS) $< -o $@ $(ALL_LDFLAGS) $(STATIC) -lm

examples: $(EXAMPLES)

# --- tests -----------------------------------------------------------------------------------
# What the tests need is listed in .ci/packages; make check installs the missing ones as root on
# Debian (tests/deps.sh). The test programs themselves only need CMocka through pkg-config.
deps-test:
	@if ! command -v pkg-config >/dev/null 2>&1 || ! pkg-config --exists cmocka; then \
	  echo "error: CMocka is needed for the tests and was not found with pkg-config."; \
	  echo "       On Debian/Ubuntu: sudo apt-get install libcmocka-dev pkg-config (or run make check as root)"; \
	  exit 1; \
	fi

$(BUILD)/tests/%: tests/%.c tests/testutil.h $(STATIC) | deps-test
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  TEST    $@")
	$(Q)$(CC) $(ALL_CFLAGS) -D_POSIX_C_SOURCE=200809L -pthread $(CMOCKA_CFLAGS) $< -o $@ $(ALL_LDFLAGS) $(STATIC) $(CMOCKA_LIBS) -lm

test-run: $(TEST_BIN)
	@set -e; for t in $(TEST_BIN); do echo "== $$t"; ./$$t; done

# Every part runs, whatever the others do; the closing line counts passed, failed and skipped.
CHECK_PARTS := test-run asan-check tsan-check crafts-check cli-check examples-check python-check pip-check header-check \
  layers-check steps-check symbols-check install-check abi-check locale-check fuzz-check fly-check fgfs-aircraft-check fmu-check docs-check \
  web-node-check web-browser-check web-firefox-check
check:
	@sh tests/deps.sh .ci/packages
	@sh tests/run_checks.sh "$(MAKE)" $(BUILD) $(CHECK_PARTS)

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer.
asan-check: deps-test
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/asan SANITIZE=1 OPT="-O1 -g" test-run

# The threads test again under ThreadSanitizer: one craft shared by states stepping on four
# threads, and whole scenarios in parallel, must show no data race. Skipped, saying so, where
# the sanitizer cannot run at all (some kernels' address-space layouts).
tsan-check: deps-test
	@mkdir -p $(BUILD)/tsan
	@printf 'int main(void) { return 0; }\n' > $(BUILD)/tsan/probe.c
	@if $(CC) -fsanitize=thread $(BUILD)/tsan/probe.c -o $(BUILD)/tsan/probe 2>/dev/null && $(BUILD)/tsan/probe; then \
	  $(MAKE) --no-print-directory BUILD=$(BUILD)/tsan SANITIZE=1 SANITIZERS="-fsanitize=thread" OPT="-O1 -g" \
	    $(BUILD)/tsan/tests/test_threads >/dev/null && \
	  TSAN_OPTIONS=halt_on_error=1 ./$(BUILD)/tsan/tests/test_threads >$(BUILD)/tsan/test_threads.log 2>&1 && \
	  echo "tsan-check: no data race with one craft on four threads (a turbulent wind's too), nor with scenarios in parallel" || \
	  { cat $(BUILD)/tsan/test_threads.log; echo "tsan-check: failed"; exit 1; }; \
	  $(MAKE) --no-print-directory BUILD=$(BUILD)/tsan SANITIZE=1 SANITIZERS="-fsanitize=thread" OPT="-O1 -g" \
	    $(BUILD)/tsan/wise >/dev/null && sh tests/check_tsan_sweep.sh $(BUILD)/tsan/wise $(BUILD)/tsan/sweep || exit 1; \
	else sh tests/skip.sh $(BUILD) tsan-check "ThreadSanitizer cannot run on this kernel"; fi

# The craft reader refuses a malformed craft folder with file, line and reason (one folder per
# kind of fault), and every shipped craft passes `wise craft check`.
crafts-check: $(CLI)
	@sh tests/check_crafts.sh $(CLI) $(CRAFT_DIRS)

# The Python binding's tests, against the library just built (standard library only; the numpy
# and plot parts run when numpy and matplotlib are there). Debian's python3-numpy and
# python3-matplotlib serve /usr/bin/python3, which a python3 earlier on PATH may not see.
PYTHON ?= $(if $(wildcard /usr/bin/python3),/usr/bin/python3,python3)
python-check: $(BUILD)/libwise.so $(CLI)
	@if command -v $(PYTHON) >/dev/null 2>&1; then \
	  CC=$(CC) WISE_CLI=$(CURDIR)/$(CLI) WISE_LIBRARY=$(CURDIR)/$(SHARED) WISE_CHECK_DIR=$(CURDIR)/$(BUILD)/check $(PYTHON) -m unittest discover -s bindings/python/tests; \
	else echo "python-check: $(PYTHON) not found; the Python binding is not tested"; exit 1; fi

# pip install bindings/python into a fresh venv with no package index, and the installed package
# finding the library make install put in a prefix (tests/check_pip.sh).
pip-check: lib $(CLI)
	@if command -v $(PYTHON) >/dev/null 2>&1; then sh tests/check_pip.sh $(PYTHON) "$(MAKE)" $(BUILD); \
	else sh tests/skip.sh $(BUILD) pip-check "$(PYTHON) not found"; fi

# Every command the docs show is run and every output they show compared with what the code prints
# (tests/check_docs.py; the convention is docs/contributing-docs.md); the manual pages against the
# readers' keys.
docs-check: lib examples $(CLI) $(BUILD)/tests/test_eom
	@if command -v $(PYTHON) >/dev/null 2>&1; then $(PYTHON) tests/check_docs.py . $(BUILD) $(PYTHON); \
	else sh tests/skip.sh $(BUILD) docs-check "$(PYTHON) not found: the docs' commands are not run"; fi

# The readers and writers in a comma-decimal host locale (de_DE, generated into build/locale).
$(BUILD)/tests/locale_numbers: tests/locale_numbers.c tests/testutil.h $(STATIC) | deps-test
	@mkdir -p $(@D)
	$(Q)$(CC) $(ALL_CFLAGS) -D_POSIX_C_SOURCE=200809L $(CMOCKA_CFLAGS) $< -o $@ $(ALL_LDFLAGS) $(STATIC) $(CMOCKA_LIBS) -lm

locale-check: $(BUILD)/tests/locale_numbers
	@if ! command -v localedef >/dev/null 2>&1 || [ ! -d /usr/share/i18n/locales ] || [ ! -f /usr/share/i18n/locales/de_DE ]; then \
	  sh tests/skip.sh $(BUILD) locale-check "localedef or the de_DE locale source not found (Debian: locales)"; \
	else mkdir -p $(BUILD)/locale && \
	  { [ -d $(BUILD)/locale/de_DE.UTF-8 ] || localedef -i de_DE -f UTF-8 $(BUILD)/locale/de_DE.UTF-8 >/dev/null 2>&1 || true; } && \
	  LOCPATH=$(CURDIR)/$(BUILD)/locale ./$(BUILD)/tests/locale_numbers && \
	  echo "locale-check: CSV, scenario files and summaries read and written the same under de_DE.UTF-8"; fi

# Fuzzing. make check replays the seed corpus (tests/fuzz/corpus/) through every target under
# AddressSanitizer and UndefinedBehaviorSanitizer; make fuzz runs libFuzzer (clang) on each for
# FUZZ_SECONDS, new inputs going to build/fuzz/corpus-TARGET.
FUZZ_TARGETS := scenario csv hull api craft study
FUZZ_SECONDS ?= 60
fuzz-check:
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/asan SANITIZE=1 OPT="-O1 -g" $(BUILD)/asan/libwise.a >/dev/null
	@mkdir -p $(BUILD)/fuzz
	@set -e; for t in $(FUZZ_TARGETS); do \
	  $(CC) $(BASE_CFLAGS) -O1 -g $(SANITIZERS) tests/fuzz/fuzz_$$t.c tests/fuzz/replay.c -o $(BUILD)/fuzz/replay_$$t \
	    $(BUILD)/asan/libwise.a -lm; \
	  printf 'fuzz-check: %s: ' $$t; ./$(BUILD)/fuzz/replay_$$t tests/fuzz/corpus/$$t; done

FUZZ_CC ?= clang
fuzz: $(GEN_CRAFTS) $(GEN_SCN)
	@mkdir -p $(BUILD)/fuzz
	@set -e; for t in $(FUZZ_TARGETS); do \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_CC) -std=c11 -O1 -g -fsanitize=fuzzer,address,undefined -ffp-contract=off -Iinclude -Isrc -I$(BUILD)/gen \
	    tests/fuzz/fuzz_$$t.c $(LIB_SRC) $(GEN_CRAFTS) $(GEN_SCN) -o $(BUILD)/fuzz/fuzz_$$t -lm; \
	  mkdir -p $(BUILD)/fuzz/corpus-$$t; \
	  ./$(BUILD)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -artifact_prefix=$(BUILD)/fuzz/ \
	    $(BUILD)/fuzz/corpus-$$t tests/fuzz/corpus/$$t; done

# wise fly: real-time pacing, and a fake FlightGear on 127.0.0.1 (net_fdm in, net_ctrls out); the
# commands of docs/flightgear.md as written, against a stand-in for fgfs.
fly-check: $(CLI) $(BUILD)/libwise.so
	@if command -v $(PYTHON) >/dev/null 2>&1; then \
	  WISE_LIBRARY=$(CURDIR)/$(SHARED) $(PYTHON) tests/check_fly.py $(CLI) && \
	  WISE_LIBRARY=$(CURDIR)/$(SHARED) $(PYTHON) tests/check_fgfs_guide.py $(CLI) docs/flightgear.md; \
	else sh tests/skip.sh $(BUILD) fly-check "$(PYTHON) not found"; fi

# wise fgfs-aircraft: the FlightGear aircraft folder of the WiSE-8 and of a folder of one's own is
# well formed and is the craft (its parts, hinges, limits; the surfaces as wise fly moves them).
fgfs-aircraft-check: $(CLI) $(BUILD)/libwise.so
	@if command -v $(PYTHON) >/dev/null 2>&1; then \
	  WISE_LIBRARY=$(CURDIR)/$(SHARED) $(PYTHON) tests/check_fgfs_aircraft.py $(CLI) $(BUILD)/fgfs-aircraft-check; \
	else sh tests/skip.sh $(BUILD) fgfs-aircraft-check "$(PYTHON) not found"; fi

# The real FlightGear, not in CHECK_PARTS (a 1.8 GB download; about 3 minutes): wise fly flies the
# turn into /usr/games/fgfs under Xvfb, FlightGear's properties read through its props server are
# compared with wise fly's time history, and screenshots of the chase view taken. Skipped, saying
# what is missing, where FlightGear, Xvfb, dbus-run-session, xwd or ImageMagick is not installed.
fgfs-check: $(CLI) $(BUILD)/libwise.so
	@missing=; \
	for p in /usr/games/fgfs Xvfb dbus-run-session xwd /usr/bin/convert $(PYTHON); do \
	  command -v $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  sh tests/skip.sh $(BUILD) fgfs-check "not installed:$$missing (Debian: apt-get install flightgear xvfb dbus-daemon x11-apps imagemagick)"; \
	else WISE_LIBRARY=$(CURDIR)/$(SHARED) $(PYTHON) tests/check_fgfs_real.py $(CLI) $(BUILD)/fgfs-check; fi

# The wise program: help, bad input, output files.
cli-check: $(CLI)
	@BUILD=$(BUILD) sh tests/check_cli.sh $(CLI)

# The examples run to the end, and the swapped-in propeller trims and holds the thesis' cruise.
examples-check: $(EXAMPLES)
	@./$(BUILD)/examples/link_and_step >/dev/null
	@./$(BUILD)/examples/swap_model > $(BUILD)/examples/swap_model.out
	@grep -q "^cruise trim on the disc" $(BUILD)/examples/swap_model.out && \
	  awk '/^after 20 s:/ { dv = $$5 - 40; dh = $$9; ok = (dv * dv < 1e-4 && dh * dh < 1e-4) } \
	       END { exit !ok }' $(BUILD)/examples/swap_model.out || \
	  { echo "examples-check: swap_model did not trim and hold the cruise:"; cat $(BUILD)/examples/swap_model.out; exit 1; }
	@echo "examples-check: link_and_step and swap_model run; the swapped propeller holds the cruise"

# Every public header compiles on its own, as C11 and as C++.
header-check:
	@mkdir -p $(BUILD)/hdr
	@set -e; for h in include/wise/*.h; do \
	  n=$$(basename $$h .h); printf '#include <wise/%s.h>\n' $$n > $(BUILD)/hdr/$$n.c; \
	  $(CC) -std=c11 $(WARN) -Iinclude -fsyntax-only $(BUILD)/hdr/$$n.c; \
	  if command -v c++ >/dev/null 2>&1; then \
	    c++ -std=c++11 -Wall -Wextra -Wpedantic -Werror -Iinclude -fsyntax-only -x c++ $(BUILD)/hdr/$$n.c; fi; \
	done; echo "header-check: every public header compiles alone as C11 and C++"

# Nothing exported by accident: the shared library's symbols are exactly the WISE_API functions.
symbols-check: $(BUILD)/libwise.so
	@sh tests/check_symbols.sh $(SHARED) include/wise

# Install into a scratch DESTDIR and build an example with nothing but pkg-config.
install-check: lib
	@rm -rf $(BUILD)/stage
	@$(MAKE) --no-print-directory install DESTDIR=$(CURDIR)/$(BUILD)/stage PREFIX=/usr/local >/dev/null
	@sh tests/check_install.sh $(CURDIR)/$(BUILD)/stage /usr/local examples/link_and_step.c $(BUILD)/stage-example
	@for f in share/man/man1/wise.1 $(patsubst man/%,share/man/man5/%,$(wildcard man/*.5)) bin/wise $(patsubst data/%,share/wise/%,$(wildcard data/scenarios/*.scn)); do \
	  [ -f $(BUILD)/stage/usr/local/$$f ] || { echo "install-check: /usr/local/$$f is not installed"; exit 1; }; done; \
	  if command -v groff >/dev/null 2>&1; then for m in $(BUILD)/stage/usr/local/share/man/man*/*; do \
	    w=$$(groff -man -ww -z $$m 2>&1); [ -z "$$w" ] || { echo "install-check: $$m: $$w"; exit 1; }; done; fi; \
	  s=$(BUILD)/stage/usr/local/share/wise/scenarios; \
	  $(BUILD)/stage/usr/local/bin/wise run $$s/cruise.scn | grep -q "end time: 40.00 s" || { echo "install-check: the installed cruise.scn does not fly"; exit 1; }; \
	  echo "install-check: the manual pages ($$(cd $(BUILD)/stage/usr/local/share/man && ls man*/* | tr '\n' ' '| sed 's/ $$//')) and the $$(ls $$s | wc -l) shipped flights are installed; the installed cruise.scn flies"
	@PYDIR=$$($(MAKE) --no-print-directory -s print-pydir PREFIX=/usr/local); \
	  if [ -n "$$PYDIR" ]; then \
	    v=$$(cd / && WISE_LIBRARY=$(CURDIR)/$(BUILD)/stage/usr/local/lib/libwise.so.$(MAJOR) \
	         PYTHONPATH=$(CURDIR)/$(BUILD)/stage$$PYDIR $(PYTHON) -c "import wise; print(wise.version())") && \
	    grep -q "LIBDIR = \"/usr/local/lib\"" $(CURDIR)/$(BUILD)/stage$$PYDIR/wise/_install.py && \
	    echo "install-check: the Python package in $$PYDIR imports: wise.version() = $$v" || \
	    { echo "install-check: the installed Python package does not import"; exit 1; }; \
	  fi

print-pydir:
	@echo "$(PYDIR)"

# Each shipped flight at its file's step against the same flight at dt = 1e-4 (tools/step_study.py).
steps-check: $(CLI)
	@if command -v $(PYTHON) >/dev/null 2>&1; then $(PYTHON) tools/step_study.py $(CLI) --check; \
	else sh tests/skip.sh $(BUILD) steps-check "$(PYTHON) not found: the shipped steps are not checked"; fi

# The library's layers (env < core < models < analysis < run < io): by symbols and by includes.
layers-check: lib
	@sh tests/check_layers.sh $(LIB_OBJ)
	@mkdir -p $(BUILD)/layers-probe/obj/src/run
	@printf '#include <wise/wise8.h>\nint wise_probe(void);\nint wise_probe(void) { wise_craft *c; return wise_wise8_create(0, &c); }\n' \
	  > $(BUILD)/layers-probe/probe.c
	@$(CC) $(BASE_CFLAGS) -c $(BUILD)/layers-probe/probe.c -o $(BUILD)/layers-probe/obj/src/run/probe.o
	@if WISE_GENERIC_SOURCES=/dev/null sh tests/check_layers.sh $(LIB_OBJ) $(BUILD)/layers-probe/obj/src/run/probe.o \
	    > $(BUILD)/layers-probe/out 2>&1; then \
	  echo "layers-check: a WiSE-8 call in generic code (src/run) was not refused"; exit 1; \
	else grep -q 'probe.o calls wise_wise8_create' $(BUILD)/layers-probe/out && \
	  echo "layers-check: a WiSE-8 call planted in src/run is refused, as it should be"; fi

# The ABI against the committed baseline (abi/libwise.abi); only incompatible changes fail.
abi-check: $(BUILD)/libwise.so
	@BUILD=$(BUILD) sh tests/check_abi.sh $(SHARED) abi/libwise.abi abi/suppressions.abignore
	@if command -v $(PYTHON) >/dev/null 2>&1; then $(PYTHON) tests/check_layout.py $(CC) include/wise abi/layout.txt --first-sizes src/core/first_size.h; \
	else sh tests/skip.sh $(BUILD) layout-check "$(PYTHON) not found: the struct layout table is not checked"; fi

abi-baseline: $(BUILD)/libwise.so
	@mkdir -p abi
	abidw --no-corpus-path --out-file abi/libwise.abi $(SHARED)
	$(PYTHON) tests/check_layout.py $(CC) include/wise abi/layout.txt --write --first-sizes src/core/first_size.h --write-first-sizes

# --- benchmarks, the main job ----------------------------------------------------------------
# Benchmarks link the static library with malloc wrapped, to count what a step allocates.
$(BUILD)/bench/%: bench/%.c bench/bench.h $(STATIC)
	@mkdir -p $(@D)
	@$(if $(V),:,echo "  BENCH   $@")
	$(Q)$(CC) $(ALL_CFLAGS) -pthread -D_POSIX_C_SOURCE=200809L $< -o $@ $(ALL_LDFLAGS) -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc \
	    $(STATIC) -lm

bench: $(BENCH_BIN)
	@set -e; for b in $(BENCH_BIN); do ./$$b; done
	@if [ -z "$(WEB_TOOLS_MISSING)" ]; then $(MAKE) --no-print-directory bench-web; \
	 else echo "bench-web: not run, not found: $(WEB_TOOLS_MISSING)"; fi

# The station's frame rate and real-time lag in headless Chromium (CRUISE_SECONDS, default 60).
bench-web: web-build
	@cd web && WISE_WEB=$(WEB) CHROMIUM=$(CHROMIUM) node tests/measure.mjs

# The WiSE-8's hydrostatic tables from its hull: run after changing [hull] in data/crafts/wise8/craft.ini.
$(BUILD)/tools/hydrotables: tools/hydrotables.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $< -o $@ $(ALL_LDFLAGS) $(STATIC) -lm

$(BUILD)/tools/hullreport: tools/hullreport.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $< -o $@ $(ALL_LDFLAGS) $(STATIC) -lm

hull-report: $(BUILD)/tools/hullreport
	@$(BUILD)/tools/hullreport

hydro-tables: $(BUILD)/tools/hydrotables
	$(BUILD)/tools/hydrotables data/crafts/wise8

# The main job: the thesis' take-off, its summary and its time history.
run: $(CLI)
	./$(CLI) run takeoff --out $(BUILD)/takeoff.csv --force

# --- WebAssembly and the live station (web/) -----------------------------------------------------
# The same sources built by Debian's emscripten; its optimiser finds node-acorn only on NODE_PATH.
EMCC ?= emcc
EMCC_ENV := NODE_PATH=/usr/share/nodejs
WEB := $(BUILD)/web
WASM_JS := $(WEB)/js/libwise.mjs
WASM_LAYOUT := $(WEB)/js/layout.mjs
# Exported: every WISE_API function of the headers, and malloc/free for the binding's buffers.
WASM_EXPORTS = $(shell sh tools/wasm_exports.sh include/wise)
WASM_FLAGS := -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createWise -sALLOW_MEMORY_GROWTH=1 \
  -sENVIRONMENT=web,worker -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8,FS
WEB_SRC := $(sort $(wildcard web/src/*.mjs web/src/*.js web/*.html web/*.css))
FLIGHTS := takeoff cruise turn landing

$(WASM_JS): $(LIB_SRC) $(GEN_CRAFTS) $(GEN_SCN) $(wildcard include/wise/*.h src/*/*.h)
	@mkdir -p $(@D)
	@echo "  EMCC    $@"
	$(Q)$(EMCC_ENV) $(EMCC) -std=c11 -O2 -ffp-contract=off -Iinclude -Isrc -I$(BUILD)/gen $(LIB_SRC) $(GEN_CRAFTS) $(GEN_SCN) \
	    -o $@ $(WASM_FLAGS) '-sEXPORTED_FUNCTIONS=[$(WASM_EXPORTS)]'

$(WASM_LAYOUT): tools/jslayout.c $(wildcard include/wise/*.h)
	@mkdir -p $(BUILD)/wasm $(@D)
	@echo "  GEN     $@ (struct layouts for wasm32)"
	$(Q)$(EMCC_ENV) $(EMCC) -std=c11 $(WARN) -Iinclude $< -sSINGLE_FILE=1 -o $(BUILD)/wasm/jslayout.cjs
	$(Q)node $(BUILD)/wasm/jslayout.cjs > $@.tmp && mv $@.tmp $@

wasm: $(WASM_JS) $(WASM_LAYOUT)

web/node_modules/.package-lock.json: web/package.json web/package-lock.json
	cd web && npm ci --no-audit --no-fund --loglevel=error

# The station's files, the browser libraries from npm, and the shipped flights' time histories
# (flown by the native program) for the replay.
web-build: wasm $(CLI) web/node_modules/.package-lock.json
	@mkdir -p $(WEB)/js $(WEB)/vendor $(WEB)/flights
	@cp web/index.html web/station.css $(WEB)/
	@cp web/src/*.mjs $(WEB)/js/
	@cp web/node_modules/three/build/three.module.js web/node_modules/three/build/three.core.js $(WEB)/vendor/
	@cp web/node_modules/three/examples/jsm/controls/OrbitControls.js $(WEB)/js/
	@for f in $(FLIGHTS); do [ $(WEB)/flights/$$f.csv -nt $(CLI) ] || ./$(CLI) run $$f --out $(WEB)/flights/$$f.csv --force >/dev/null; done
	@echo "web-build: the station is in $(WEB)/"

# The JavaScript binding and the station's parts under node, and the same scenarios flown natively
# and in WebAssembly compared.
$(BUILD)/native_summaries.json: tests/native_summaries.c $(STATIC)
	@$(CC) $(ALL_CFLAGS) $< -o $(BUILD)/native_summaries $(ALL_LDFLAGS) $(STATIC) -lm
	@./$(BUILD)/native_summaries > $@.tmp && mv $@.tmp $@

WEB_TOOLS_MISSING = $(strip $(if $(shell command -v $(EMCC)),,emcc (Debian: emscripten)) \
  $(if $(shell command -v node),,node) $(if $(shell command -v npm),,npm))
web-node-check:
	@if [ -n "$(WEB_TOOLS_MISSING)" ]; then sh tests/skip.sh $(BUILD) web-node-check "not found: $(WEB_TOOLS_MISSING)"; \
	else $(MAKE) --no-print-directory web-build $(BUILD)/native_summaries.json && \
	  cd web && WISE_WEB=$(WEB) WISE_NATIVE_SUMMARIES=$(BUILD)/native_summaries.json \
	    node --test tests/wise.test.mjs tests/native.test.mjs tests/parts.test.mjs; fi

# The station in headless Chromium (Debian's chromium, driven by playwright-core from npm).
CHROMIUM ?= /usr/bin/chromium
web-browser-check:
	@if [ -n "$(WEB_TOOLS_MISSING)" ]; then sh tests/skip.sh $(BUILD) web-browser-check "not found: $(WEB_TOOLS_MISSING)"; \
	elif [ ! -x "$(CHROMIUM)" ]; then sh tests/skip.sh $(BUILD) web-browser-check "no Chromium at $(CHROMIUM) (Debian: chromium)"; \
	else $(MAKE) --no-print-directory web-build && \
	  cd web && WISE_WEB=$(WEB) CHROMIUM=$(CHROMIUM) node --test --test-concurrency=1 tests/station.test.mjs; fi

# The station in Firefox (Debian's firefox-esr): under Xvfb (its software WebGL) and headless (no
# WebGL); the page reports what it shows to the test's server. Skipped where either is missing.
FIREFOX ?= /usr/bin/firefox-esr
XVFB ?= /usr/bin/Xvfb
web-firefox-check:
	@if [ -n "$(WEB_TOOLS_MISSING)" ]; then sh tests/skip.sh $(BUILD) web-firefox-check "not found: $(WEB_TOOLS_MISSING)"; \
	elif [ ! -x "$(FIREFOX)" ] || [ ! -x "$(XVFB)" ]; then sh tests/skip.sh $(BUILD) web-firefox-check "no $(FIREFOX) or $(XVFB) (Debian: firefox-esr xvfb)"; \
	else $(MAKE) --no-print-directory web-build && \
	  cd web && WISE_WEB=$(WEB) FIREFOX=$(FIREFOX) XVFB=$(XVFB) node --test --test-concurrency=1 tests/firefox.test.mjs; fi

# Builds the station and serves it on localhost (PORT, default 8088) until Ctrl-C.
PORT ?= 8088
web: web-build
	node web/serve.mjs $(WEB) $(PORT)

# --- install ---------------------------------------------------------------------------------
install: install-lib install-headers install-pc install-bin install-man install-data install-python

# The Python package: into the first of this Python's site folders under PREFIX (Debian's
# /usr/local/lib/python3.X/dist-packages for /usr/bin/python3), else the standard prefix layout;
# it is told where the library went.
PYDIR ?= $(shell $(PYTHON) -c 'import site, sysconfig; p = "$(PREFIX)".rstrip("/"); \
  c = [d for d in site.getsitepackages() if d.startswith(p + "/")]; \
  print(c[0] if c else sysconfig.get_path("purelib", "posix_prefix", vars={"base": p, "platbase": p}))' 2>/dev/null)
install-python:
	@if [ -z "$(PYDIR)" ]; then echo "install-python: $(PYTHON) not found; the Python package is not installed"; exit 0; fi; \
	install -d $(DESTDIR)$(PYDIR)/wise && \
	install -m 644 bindings/python/wise/*.py $(DESTDIR)$(PYDIR)/wise/ && \
	printf '"""Written by make install."""\nLIBDIR = "%s"\n' "$(LIBDIR)" > $(DESTDIR)$(PYDIR)/wise/_install.py && \
	echo "  installed the Python package in $(DESTDIR)$(PYDIR)/wise"

install-bin: $(CLI)
	install -d $(DESTDIR)$(BINDIR)
	install -m 755 $(CLI) $(DESTDIR)$(BINDIR)/wise

install-man:
	install -d $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5
	install -m 644 man/wise.1 $(DESTDIR)$(MANDIR)/man1/wise.1
	install -m 644 $(wildcard man/*.5) $(DESTDIR)$(MANDIR)/man5/

# The shipped flights as files, to copy and edit (the library has them compiled in).
install-data:
	install -d $(DESTDIR)$(DATADIR)/wise/scenarios
	install -m 644 data/scenarios/*.scn $(DESTDIR)$(DATADIR)/wise/scenarios/
	@for d in $(CRAFT_DIRS); do install -d $(DESTDIR)$(DATADIR)/wise/crafts/$$(basename $$d) && \
	  install -m 644 $$d/* $(DESTDIR)$(DATADIR)/wise/crafts/$$(basename $$d)/ || exit 1; done

install-lib: lib
	install -d $(DESTDIR)$(LIBDIR)
	install -m 644 $(STATIC) $(DESTDIR)$(LIBDIR)/
	install -m 755 $(SHARED) $(DESTDIR)$(LIBDIR)/
	ln -sf libwise.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libwise.so

install-headers:
	install -d $(DESTDIR)$(INCLUDEDIR)/wise
	install -m 644 include/wise/*.h $(DESTDIR)$(INCLUDEDIR)/wise/

install-pc:
	install -d $(DESTDIR)$(PKGCONFIGDIR)
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	    -e 's|@VERSION@|$(VERSION)|' wise.pc.in > $(DESTDIR)$(PKGCONFIGDIR)/wise.pc

uninstall:
	rm -f $(DESTDIR)$(LIBDIR)/libwise.a $(DESTDIR)$(LIBDIR)/libwise.so.$(VERSION) \
	      $(DESTDIR)$(LIBDIR)/$(SONAME) $(DESTDIR)$(LIBDIR)/libwise.so $(DESTDIR)$(PKGCONFIGDIR)/wise.pc
	rm -rf $(DESTDIR)$(INCLUDEDIR)/wise
	rm -f $(DESTDIR)$(BINDIR)/wise $(DESTDIR)$(MANDIR)/man1/wise.1 $(patsubst man/%,$(DESTDIR)$(MANDIR)/man5/%,$(wildcard man/*.5))
	rm -rf $(DESTDIR)$(DATADIR)/wise
	if [ -n "$(PYDIR)" ]; then rm -rf $(DESTDIR)$(PYDIR)/wise; fi

clean:
	rm -rf $(BUILD)

help:
	@echo "make            build libwise.a, libwise.so.$(MAJOR) and the examples into $(BUILD)/"
	@echo "make run        the main job"
	@echo "make check      every test part, then one line: N passed, N failed, N skipped"
	@echo "make bench      benchmark programs (they print figures, assert nothing about time)"
	@echo "make wasm       the library as WebAssembly (Debian's emscripten) into $(BUILD)/web/js/"
	@echo "make web        build the live station and serve it on http://127.0.0.1:$(PORT)/"
	@echo "make fuzz       every fuzz target under libFuzzer for FUZZ_SECONDS (60) each"
	@echo "make install    library, headers and wise.pc under PREFIX ($(PREFIX)), honours DESTDIR"
	@echo "make uninstall  remove what install put there"
	@echo "make clean      remove $(BUILD)/"

-include $(LIB_OBJ:.o=.d) $(FMU_OBJ:.o=.d)
