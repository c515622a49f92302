# The host layer: files, parsers, the motor database. Needs libxml2 and zlib (and minizip for .ork
# ZIP containers, from a later issue).
libxml2 = dependency('libxml-2.0', required: get_option('io'))
zlib = dependency('zlib', required: get_option('io'))
# minizip (Debian's libminizip-dev) reads and writes the ZIP container of .ork 22.02 and later: a
# well-kept ZIP implementation on top of zlib, rather than one of our own.
minizip = dependency('minizip', required: get_option('io'))

if libxml2.found() and zlib.found() and minizip.found()
  io_enabled = true
  io_sources = files(
    'file.c',
    'ork-fields.c',
    'ork-read.c',
    'ork-write.c',
    'ork-order.c',
    'rkt-read.c',
    'flight.c',
    'motorfile.c',
    'eng.c',
    'rse.c',
    'motordb.c',
    'digest.c',
    'ork-ext.c',
    'ext-flight.c',
    'fly.c',
    'disprun.c',
  )
  # threads: the motor database parses a shipped motor on its first use, under a mutex, so that the
  # TUI's worker threads may ask for motors at once.
  threads = dependency('threads')
  # libmd (Debian's libmd-dev): the MD5 of the motor digest. It is host-only work (matching .ork files
  # to motor files), so it sits here on a maintained library rather than in the core, which firmware
  # builds: firmware gets its motors with their digests from `ogive motor --c`.
  libmd = dependency('libmd')
  io_deps = [libxml2, zlib, minizip, threads, libmd]

  libogive = library('ogive', io_sources,
    include_directories: [inc, include_directories('.')],
    c_args: ['-DOG_BUILDING_LIBRARY', '-D_POSIX_C_SOURCE=200809L'],
    link_whole: [libogive_core, libogive_ext],
    dependencies: io_deps + [libm],
    gnu_symbol_visibility: 'hidden',
    version: meson.project_version(),
    install: true)

  ogive_dep = declare_dependency(
    link_with: libogive,
    include_directories: inc,
    compile_args: ogive_args,
    dependencies: [libm])
  meson.override_dependency('ogive', ogive_dep)

  pkg = import('pkgconfig')
  pkg.generate(libogive,
    name: 'ogive',
    filebase: 'ogive',
    description: 'model-rocket design and flight simulation',
    extra_cflags: real_args + pkg_config_args,
    libraries_private: ['-lm'])
endif
