# docs/ installs under <datadir>/doc/ogive, with the README; the examples with their Makefile under
# <datadir>/doc/ogive/examples. The man pages (ogive.1, ogive-CMD.1 for every command, ogive-tui.1) are
# made at build time from the programs' --help by tools/make-man.py and installed in <mandir>/man1.
doc_dir = get_option('datadir') / 'doc' / 'ogive'
install_data(files('acceptance.md', 'bounds.md', 'cli.md', 'dispersion.md', 'firmware-in-the-loop.md',
                   'hil-protocol.md', 'microcontroller.md', 'motors.md', 'roll-control.md') +
             files('../README.md'),
             install_dir: doc_dir)
install_data(files('../examples/Makefile', '../examples/estes-c6.h', '../examples/first-flight.c',
                   '../examples/firmware.c', '../examples/controller.c', '../examples/host-fly.c', '../examples/hil-board.c'),
             install_dir: doc_dir / 'examples')

man_made = false
if tools_enabled and (not is_cross or meson.has_exe_wrapper())
  # a cross build runs the programs through the cross file's exe_wrapper, which it repeats as the
  # property exe_wrapper_for_scripts (Meson gives a script no other way to it)
  man_wrapper = is_cross ? ['--'] + meson.get_external_property('exe_wrapper_for_scripts', []) : []
  man_args = [meson.current_build_dir() / 'man', meson.project_version(), ogive_cli]
  man_deps = [ogive_cli]
  if tui_enabled
    man_args += [ogive_tui]
    man_deps += [ogive_tui]
  endif
  custom_target('man-pages',
    output: 'man-pages.stamp',
    command: [import('python').find_installation(), meson.project_source_root() / 'tools' / 'make-man.py',
              '--stamp', '@OUTPUT@'] + man_args + man_wrapper,
    depends: man_deps,
    build_by_default: true)
  meson.add_install_script('sh', '-c',
    'mkdir -p "$MESON_INSTALL_DESTDIR_PREFIX/$1" && cp "$2"/*.1 "$MESON_INSTALL_DESTDIR_PREFIX/$1/"',
    'sh', get_option('mandir') / 'man1', meson.current_build_dir() / 'man')
  man_made = true
elif tools_enabled
  why_not += {'man': 'a cross build whose cross file has no exe_wrapper'}
endif
