# The `ogive` command line. Each subcommand lives in its own file and is listed in tools/ogive.c.
ogive_cli_sources = files(
  'ogive.c',
  'cmd_info.c',
  'cmd_motors.c',
  'cmd_parts.c',
  'cmd_sim.c',
  'cmd_compare.c',
  'cmd_bench.c',
  'common.c',
  'warnings.c',
  'figures.c',
  'cli-units.c',
  '../tui/units.c', # the one units module, the TUI's and the command line's
  'args.c',
  'json.c',
  'cmd_aero.c',
  'cmd_hil.c',
  'cmd_dispersion.c',
  'cmd_optimize.c',
  'cmd_draw.c',
  'man.c',
  '../firmware/fc-loop.c',
  '../firmware/flight-computer/fc.c',
  '../firmware/flight-computer/fc-fake.c',
  '../firmware/flight-computer/fc-link.c',
  '../firmware/hil/hil-proto.c',
  '../firmware/hil/hil-run.c',
  '../firmware/hil/hil-serial.c',
) + datadir_src
# ogive-datadir: the source tree, for the programs run from this build directory (tools/datadir.h);
# not installed.
configure_file(output: 'ogive-datadir', configuration: datadir_uninstalled,
  input: meson.project_source_root() / 'tools' / 'ogive-datadir.in')

if io_enabled
  ogive_cli = executable('ogive', ogive_cli_sources,
    dependencies: [ogive_dep, minizip],
    include_directories: include_directories('../tui', '../firmware'),
    c_args: ['-D_POSIX_C_SOURCE=200809L', '-DOG_VERSION="' + meson.project_version() + '"'] + datadir_args,
    install: true)
endif

if io_enabled
  test('ogive-info', ogive_cli, args: ['info', '--example'], suite: 'tools')
  test('ogive-motors', ogive_cli, args: ['motors', '--json'], suite: 'tools')
  # the shipped motors as tools/datadir.h finds them: beside the program in the build tree, through
  # OGIVE_DATADIR (which, set, is the only place looked at)
  datadir_env = {'HOME': '/nonexistent', 'XDG_DATA_HOME': '', 'XDG_CACHE_HOME': '', 'OGIVE_MOTORS': ''}
  test('ogive-datadir-build-tree', ogive_cli, args: ['motor', 'C6'], env: datadir_env, suite: 'tools')
  test('ogive-datadir-env', ogive_cli, args: ['motor', 'C6'], suite: 'tools',
       env: datadir_env + {'OGIVE_DATADIR': meson.project_source_root()})
  test('ogive-datadir-env-missing', ogive_cli, args: ['motor', 'C6'], suite: 'tools', should_fail: true,
       env: datadir_env + {'OGIVE_DATADIR': meson.current_build_dir() / 'no-such-dir'})
  test('ogive-motor', ogive_cli, args: ['motor', meson.project_source_root() / 'tests' / 'data' / 'approx-Estes_C6.eng'],
       suite: 'tools')
  # motors add: a good file goes into HOME's ~/.local/share/ogive/motors, a bad one is refused (exit 1)
  add_home = meson.current_build_dir()
  test('ogive-motors-add', ogive_cli,
       args: ['motors', 'add', meson.project_source_root() / 'tests' / 'data' / 'approx-Estes_C6.eng'],
       env: ['HOME=' + add_home], suite: 'tools')
  test('ogive-motors-add-bad', ogive_cli,
       args: ['motors', 'add', meson.project_source_root() / 'tests' / 'data' / 'mini.ork'],
       env: ['HOME=' + add_home], suite: 'tools', should_fail: true)
  test('ogive-motor-c', ogive_cli, args: ['motor', '--c', 'Estes', 'C6'], suite: 'tools')
  mini = meson.project_source_root() / 'tests' / 'data' / 'mini.ork'
  test('ogive-info-ork', ogive_cli, args: ['info', mini, '--json'], suite: 'tools')
  test('ogive-sim', ogive_cli, args: ['sim', mini, '--json'], suite: 'tools')
  test('ogive-sim-csv', ogive_cli, args: ['sim', mini, '--csv', meson.current_build_dir() / 'mini.csv'], suite: 'tools')
  test('ogive-bench', ogive_cli, args: ['bench', mini, '-n', '3', '--json'], suite: 'tools')
  test('ogive-sim-missing', ogive_cli, args: ['sim', mini + '.nope'], suite: 'tools', should_fail: true)
  test('ogive-aero', ogive_cli, args: ['aero', '--example', '--mach', '0.5', '--aoa', '2'], suite: 'tools')
  test('ogive-aero-json', ogive_cli, args: ['aero', '--example', '--json'], suite: 'tools')
  test('ogive-aero-sweep', ogive_cli, args: ['aero', '--example', '--sweep', 'mach', '0:2:0.1', '--json'],
       suite: 'tools')
  test('ogive-aero-bad-option', ogive_cli, args: ['aero', '--example', '--mach', 'fast'], suite: 'tools',
       should_fail: true)
endif

# The shipped motor database, motors/thrustcurve.ogm, is written by ogive-make-motordb (not installed;
# docs/motors.md says how to regenerate it).
if io_enabled
  ogive_make_motordb = executable('ogive-make-motordb', files('make-motordb.c'),
    dependencies: [ogive_dep, zlib],
    c_args: ['-D_POSIX_C_SOURCE=200809L'],
    install: false)
  # the committed database is what the tool makes of the reference sets, byte for byte (skipped, 77,
  # when ../shared is not there)
  motor_sets = meson.project_source_root() / '..' / 'shared' / 'reference' / 'motors'
  if get_option('real') == 'double'
    regenerated = meson.current_build_dir() / 'thrustcurve-regenerated.ogm'
    test('make-motordb-reproduces', find_program('sh'),
      args: ['-c', 'for s in openrocket-2025/thrustcurves.jsonl thrustcurve-2010 thrustcurve-2015; do ' +
             'test -e "$3/$s" || { echo "skipped: $3/$s is not there"; exit 77; }; done; ' +
             '"$1" --date 2026-12-23 -o "$2" "$3/openrocket-2025/thrustcurves.jsonl" "$3/thrustcurve-2010" ' +
             '"$3/thrustcurve-2015" && cmp "$2" "$4"',
             'sh', ogive_make_motordb, regenerated, motor_sets,
             meson.project_source_root() / 'motors' / 'thrustcurve.ogm'],
      suite: 'reference')
    # the order in which the tool ranks OpenRocket's list (which decides the motor a design without
    # digests flies) is the order OpenRocket's own database reports (tools/oracle/DbOrder.java)
    test('make-motordb-openrocket-order', find_program('sh'),
      args: ['-c', 'test -e "$3" || { echo "skipped: $3 is not there"; exit 77; }; ' +
             '"$1" --date 2026-12-23 --openrocket-order "$2.order" -o "$2" "$3" && cmp "$2.order" "$4"',
             'sh', ogive_make_motordb, meson.current_build_dir() / 'openrocket-order.ogm',
             motor_sets / 'openrocket-2025' / 'thrustcurves.jsonl',
             meson.project_source_root() / 'tests' / 'data' / 'motors' / 'openrocket-order.tsv'],
      suite: 'reference')
  endif
endif

# The shipped parts database, parts/openrocket.ogp, is written by ogive-make-partsdb (not installed;
# docs/parts.md says how to regenerate it) from the openrocket-database project's catalogues.
if io_enabled
  ogive_make_partsdb = executable('ogive-make-partsdb', files('make-partsdb.c'),
    dependencies: [libxml2, libmd, zlib, libm],
    c_args: ['-D_POSIX_C_SOURCE=200809L', '-D_DEFAULT_SOURCE'],
    install: false)
  # the committed database is what the tool makes of the catalogues at the pinned commit, byte for
  # byte; the catalogues come from the project's mirror beside the source tree (skipped, 77, when
  # that mirror or that commit is not there)
  parts_mirror = meson.project_source_root() / '..' / '.mirror' / 'openrocket+openrocket-database' / 'repo'
  if get_option('real') == 'double'
    test('make-partsdb-reproduces', find_program('make-partsdb-check.sh'),
      args: [ogive_make_partsdb, parts_mirror, meson.project_source_root() / 'parts',
             meson.current_build_dir() / 'parts-regenerated'],
      suite: 'reference')
  endif
endif

# The reference flight computer as a program on a serial link (hardware in the loop, docs/hil-protocol.md)
ogive_fc_hil = executable('ogive-fc-hil',
  files('../firmware/fc-hil.c', '../firmware/flight-computer/fc.c', '../firmware/flight-computer/fc-fake.c', '../firmware/flight-computer/fc-link.c', '../firmware/hil/hil-proto.c', '../firmware/hil/hil-serial.c'),
  dependencies: [libm],
  install: false)

if io_enabled
  # hardware in the loop on the bundled mini design (tests/data/mini.ork, an Estes C6-5)
  hil_checks = ['--add-drogue', '0.15', '--check-drogue', '0.5', '--check-main', '150:5',
                '--check-no-fire-under-thrust', '--check-min-altitude', '50']
  test('hil-in-process', ogive_cli, args: ['hil', mini, '--in-process'] + hil_checks, suite: 'tools')
  test('hil-pty', find_program('hil-test.sh'), args: [meson.project_build_root(), mini],
       depends: [ogive_cli, ogive_fc_hil], suite: 'tools', timeout: 120)
  # real time: the flight computer on the pty, paced by the wall clock to just past apogee (12 s)
  test('hil-realtime', ogive_cli,
       args: ['hil', mini, '--pty', '--exec', ogive_fc_hil.full_path() + ' {}',
              '--realtime', '--max-time', '12', '--add-drogue', '0.15', '--check-drogue', '0.5'],
       depends: [ogive_fc_hil], suite: 'tools', timeout: 60, priority: 5) # started first: 12 s
  # hostile boards (firmware/flight-computer/fc-fake.h): each fails with its reason, in process and on a pty
  foreach m : ['in-process', 'pty']
    test('hil-hostile-' + m, find_program('hil-hostile.sh'), args: [m, meson.project_build_root(), mini],
         depends: [ogive_cli, ogive_fc_hil], suite: 'tools', timeout: 120, priority: m == 'pty' ? 5 : 0)
  endforeach
  # the dual-deployment reference design, the channels by the design's roles (skipped without ../shared)
  foreach m : ['in-process', 'pty']
    test('hil-dual-' + m, find_program('hil-dual.sh'), args: [m, meson.project_build_root(), '--max-time', '33'],
         depends: [ogive_cli, ogive_fc_hil], suite: 'tools', timeout: 60)
  endforeach
  # a check that fails fails the run (the main is at 150 m, not 100 +- 1)
  test('hil-check-fails', ogive_cli, args: ['hil', mini, '--in-process', '--add-drogue', '0.15',
       '--check-main', '100:1'], suite: 'tools', should_fail: true)
  test('hil-bad-rate', ogive_cli, args: ['hil', mini, '--in-process', '--frame-rate', '0'], suite: 'tools',
       should_fail: true)
  test('hil-no-link', ogive_cli, args: ['hil', mini], suite: 'tools', should_fail: true)
endif

# Load time of designs and motor directories: ogive-bench-load PATH... (not a test; tools/bench.sh runs
# it on the reference set, docs/motors.md gives figures).
if io_enabled
  executable('ogive-bench-load', files('bench-load.c'),
    dependencies: [ogive_dep],
    c_args: ['-D_POSIX_C_SOURCE=200809L'],
    install: false)
  # the steps of each flight phase, and under callgrind their instructions (tools/bench.sh --phases)
  executable('ogive-bench-phases', files('bench-phases.c'),
    dependencies: [ogive_dep],
    install: false)
  # the integrators against the converged flight (docs/integrator.md; not a test: minutes)
  executable('ogive-integrator-check', files('integrator-check.c'),
    dependencies: [ogive_dep],
    install: false)
endif

# Firmware in the loop (docs/firmware-in-the-loop.md): the flight computer of firmware/flight-computer/ (plain
# C99, no ogive) deploying the recovery of a .ork design. Also run on the reference design when
# ../shared/reference is there; tests/test_fc.c checks the figures.
if io_enabled
  ogive_fc_demo = executable('ogive-fc-demo',
    files('../firmware/fc-demo.c', '../firmware/fc-loop.c', 'common.c', '../firmware/flight-computer/fc.c') + datadir_src,
    dependencies: [ogive_dep],
    c_args: ['-D_POSIX_C_SOURCE=200809L'] + datadir_args,
    install: false)
  fc_reference = meson.project_source_root() / '..' / 'shared' / 'reference'
  if import('fs').is_dir(fc_reference)
    foreach noise : [[], ['--noise']]
      test(noise.length() > 0 ? 'fc-demo-noise' : 'fc-demo', ogive_fc_demo,
        args: [fc_reference / 'designs' / 'v1-simple-model-rocket.ork', '--sim', '4',
               '--motors', fc_reference / 'motors' / 'thrustcurve-2010'] + noise,
        suite: 'reference')
    endforeach
  endif
endif
