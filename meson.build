project('ogive', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>= 1.0.0',
  default_options: ['c_std=c99', 'warning_level=3', 'buildtype=debugoptimized'])

cc = meson.get_compiler('c')
is_cross = meson.is_cross_build()

real_args = get_option('real') == 'float' ? ['-DOG_REAL_FLOAT'] : []
add_project_arguments(real_args, language: 'c')

# The core gets stricter warnings than the rest (as nanopb does).
core_warnings = cc.get_supported_arguments([
  '-Wconversion', '-Wcast-qual', '-Wundef', '-Wmissing-prototypes', '-Wshadow',
  '-Wstrict-prototypes', '-Wdouble-promotion', '-Wno-sign-conversion'])
# The float build computes in single precision throughout (src/core/num-priv.h): gcc's
# -fsingle-precision-constant makes a literal such as 0.5 a float there, and -Wdouble-promotion catches
# any double that is left. A compiler without that flag (clang) still builds it, promoting such
# expressions to double and back (so it gets neither -Wdouble-promotion nor clang's
# -Wimplicit-float-conversion, which would flag every such literal).
core_float_args = []
if get_option('real') == 'float'
  core_float_args = cc.get_supported_arguments(['-fsingle-precision-constant'])
  if core_float_args.length() == 0
    core_float_args = cc.get_supported_arguments(['-Wno-implicit-float-conversion'])
    core_warnings = []
  endif
endif
if get_option('real') == 'double' or core_warnings.length() == 0
  core_warnings = cc.get_supported_arguments([
    '-Wconversion', '-Wcast-qual', '-Wundef', '-Wmissing-prototypes', '-Wshadow',
    '-Wstrict-prototypes', '-Wno-sign-conversion'])
endif

inc = include_directories('include')
libm = cc.find_library('m', required: false)

subdir('include/ogive')
subdir('src/core')

io_enabled = false
if not is_cross
  subdir('src/io')
  # motors/ (thrustcurve.ogm, written by tools/make-motordb.c) goes to <datadir>/ogive/motors
  install_subdir('motors', install_dir: get_option('datadir') / 'ogive')
  # the design ogive-tui opens when it is given none (the README's quick start)
  install_data('designs/simple.ork', install_dir: get_option('datadir') / 'ogive' / 'designs')
endif

# Where the shipped motors/ and designs/ are (installed under <datadir>/ogive), and the source tree's
# copies that the programs read when they run from this build directory: tools/datadir.c, shared by
# tools/ and tui/.
datadir_src = files('tools/datadir.c')
datadir_args = [
  '-DOG_DATA_DIR="' + (get_option('prefix') / get_option('datadir') / 'ogive') + '"',
  '-DOG_SOURCE_ROOT="' + meson.project_source_root() + '"',
  '-DOG_BUILD_ROOT="' + meson.project_build_root() + '"',
]

tools_enabled = false
if not is_cross and get_option('tools').allowed()
  subdir('tools')
  tools_enabled = true
endif

# tui/ (ogive-tui, issue 8): the terminal UI, when the tui feature allows it and ncursesw is found.
tui_enabled = false
if not is_cross and get_option('tui').allowed()
  subdir('tui')
endif

tests_enabled = false
if not is_cross
  cmocka = dependency('cmocka', required: get_option('tests'))
  if cmocka.found()
    subdir('tests')
    tests_enabled = true
  endif
endif

valgrind = find_program('valgrind', required: false)
if valgrind.found()
  add_test_setup('valgrind',
    exe_wrapper: [valgrind, '--error-exitcode=1', '--leak-check=full', '--quiet'],
    timeout_multiplier: 20)
endif

summary({
  'real': get_option('real'),
  'cross build': is_cross,
  'io (libogive)': io_enabled,
  'tools': tools_enabled,
  'tui': tui_enabled,
  'tests': tests_enabled,
}, section: 'ogive')
