// OracleBatch: asks OpenRocket's core (built by ../shared/oracle/openrocket/build.sh) about many .ork
// files in one JVM, for tools/oracle-diff.py. For each file named on standard input (one path a line):
// does it load, with which warnings; the document as OpenRocket saves it again (OUTDIR/NAME, so that
// the caller can read the values OpenRocket normalised); and the first simulation flown with seed 1.
// The seed is the stepper's and the wind's, as ../shared/oracle/openrocket/ORBench.java fixes them
// (OpenRocket's PinkNoiseWindModel takes its seed when it is made, at each load, from new Random(): a
// seed set afterwards on the options leaves the turbulence random, and a flight in a turbulent wind
// then differs from load to load: 661 to 675 m for one mutant of the two-stage high-power design).
// One JSON line a file on standard output. Written for ogive; it only calls OpenRocket's public API.
//
//   java -cp openrocket-core.jar:lib/*:. OracleBatch OUTDIR < list
import com.google.inject.AbstractModule;
import info.openrocket.core.database.ComponentPresetDao;
import info.openrocket.core.database.ComponentPresetDatabase;
import info.openrocket.core.document.OpenRocketDocument;
import info.openrocket.core.document.Simulation;
import info.openrocket.core.file.GeneralRocketLoader;
import info.openrocket.core.file.GeneralRocketSaver;
import info.openrocket.core.logging.Warning;
import info.openrocket.core.models.wind.MultiLevelPinkNoiseWindModel;
import info.openrocket.core.models.wind.PinkNoiseWindModel;
import info.openrocket.core.simulation.SimulationOptions;
import info.openrocket.core.simulation.FlightData;
import info.openrocket.core.simulation.FlightEvent;
import info.openrocket.core.simulation.FlightDataBranch;
import info.openrocket.core.plugin.PluginModule;
import info.openrocket.core.startup.OpenRocketCore;

import java.io.BufferedReader;
import java.io.File;
import java.io.InputStreamReader;
import java.lang.reflect.Field;
import java.util.Locale;

public class OracleBatch {
	private static String quote(String s) {
		if (s == null)
			return "null";
		StringBuilder b = new StringBuilder("\"");
		for (char c : s.toCharArray()) {
			if (c == '"' || c == '\\')
				b.append('\\').append(c);
			else if (c < 32)
				b.append(String.format("\\u%04x", (int) c));
			else
				b.append(c);
		}
		return b.append('"').toString();
	}

	private static String number(double v) {
		return Double.isFinite(v) ? Double.toString(v) : "null";
	}

	// OpenRocket's own scrambling of a seed into the wind model's (PinkNoiseWindModel's constructor)
	private static final int WIND_SEED_RANDOMIZATION = 0x7343AA03;

	private static void windSeed(PinkNoiseWindModel m, int internal) throws ReflectiveOperationException {
		Field f = PinkNoiseWindModel.class.getDeclaredField("seed");
		f.setAccessible(true);
		f.setInt(m, internal);
		Field rs = PinkNoiseWindModel.class.getDeclaredField("randomSource");
		rs.setAccessible(true);
		rs.set(m, null);
	}

	/** The stepper's seed and the wind models' as the options would have them made with this seed. */
	static void seed(SimulationOptions opts, int seed) throws ReflectiveOperationException {
		opts.setRandomSeed(seed);
		windSeed(opts.getAverageWindModel(), seed ^ WIND_SEED_RANDOMIZATION);
		MultiLevelPinkNoiseWindModel ml = opts.getMultiLevelWindModel();
		if (ml != null) {
			Field mf = MultiLevelPinkNoiseWindModel.LevelWindModel.class.getDeclaredField("model");
			mf.setAccessible(true);
			int i = 0;
			for (MultiLevelPinkNoiseWindModel.LevelWindModel lvl : ml.getLevels())
				windSeed((PinkNoiseWindModel) mf.get(lvl), (seed * 31 + ++i) ^ WIND_SEED_RANDOMIZATION);
		}
	}

	/**
	 * Gives each motor mount of the simulation's configuration its own copy of its motor where another
	 * mount flies the same database motor, and returns how many were copied. OpenRocket's mass
	 * calculation finds a mount's burn state by the motor object (MassCalculation.calculateMountData
	 * takes the first active motor state whose motor is the same object), so two mounts of one database
	 * motor that burn at different times (the two B6 boosters of the v1 three-stage design) both weigh
	 * what the first state found in an unordered collection says: the propellant of both burns while the
	 * lower one does, or of neither. Where the file gives its components ids, that collection's order
	 * follows from them and ogive follows it under --drag openrocket (docs/acceptance.md); where it
	 * gives none (format 1.0), OpenRocket makes random ones at each load, and one file flies 214.2 m or
	 * 217.4 m from one load to the next. There, and only there, the batch gives each mount of the same
	 * motor its own copy (the same curve, digest and masses), so each burns its own, as ogive weighs it.
	 */
	static int ownMotors(OpenRocketDocument doc, Simulation sim) throws Exception {
		info.openrocket.core.rocketcomponent.FlightConfigurationId id = sim.getFlightConfigurationId();
		java.util.IdentityHashMap<info.openrocket.core.motor.Motor, Boolean> seen = new java.util.IdentityHashMap<>();
		int copied = 0;
		for (info.openrocket.core.rocketcomponent.RocketComponent c : doc.getRocket()) {
			if (!(c instanceof info.openrocket.core.rocketcomponent.MotorMount))
				continue;
			info.openrocket.core.rocketcomponent.MotorMount mount = (info.openrocket.core.rocketcomponent.MotorMount) c;
			if (!mount.isMotorMount())
				continue;
			info.openrocket.core.motor.MotorConfiguration mc = mount.getMotorConfig(id);
			info.openrocket.core.motor.Motor m = mc == null ? null : mc.getMotor();
			if (m == null)
				continue;
			if (seen.put(m, Boolean.TRUE) != null) {
				java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
				try (java.io.ObjectOutputStream out = new java.io.ObjectOutputStream(bytes)) {
					out.writeObject(m);
				}
				try (java.io.ObjectInputStream in = new java.io.ObjectInputStream(
						new java.io.ByteArrayInputStream(bytes.toByteArray()))) {
					mc.setMotor((info.openrocket.core.motor.Motor) in.readObject());
				}
				copied++;
			}
		}
		return copied;
	}

	/** Does the file give its components ids (an <id> element)? Read as text: the mutants are plain XML. */
	static boolean hasIds(File file) throws java.io.IOException {
		byte[] bytes = java.nio.file.Files.readAllBytes(file.toPath());
		return new String(bytes, java.nio.charset.StandardCharsets.ISO_8859_1).contains("<id>");
	}

	/** OpenRocket's core started headless, as every program of tools/oracle starts it. */
	static void startCore() {
		Locale.setDefault(Locale.US);
		OpenRocketCore.initialize(new PluginModule(), new AbstractModule() {
			@Override
			protected void configure() {
				bind(ComponentPresetDao.class).to(ComponentPresetDatabase.class);
			}
		});
	}

	public static void main(String[] args) throws Exception {
		startCore();
		File outdir = new File(args[0]);
		BufferedReader in = new BufferedReader(new InputStreamReader(System.in, "UTF-8"));
		String path;
		while ((path = in.readLine()) != null) {
			if (path.isEmpty())
				continue;
			File file = new File(path);
			StringBuilder j = new StringBuilder("{\"file\": ").append(quote(file.getName()));
			OpenRocketDocument doc;
			GeneralRocketLoader loader = new GeneralRocketLoader(file);
			try {
				doc = loader.load();
			} catch (Exception e) {
				j.append(", \"loads\": false, \"error\": ").append(quote(e.getClass().getSimpleName() + ": " + e.getMessage())).append("}");
				System.out.println(j);
				continue;
			}
			j.append(", \"loads\": true, \"load_warnings\": [");
			boolean first = true;
			for (Warning w : loader.getWarnings()) {
				j.append(first ? "" : ", ").append(quote(w.toString()));
				first = false;
			}
			j.append("]");
			try {
				new GeneralRocketSaver().save(new File(outdir, file.getName()), doc);
				j.append(", \"saved\": true");
			} catch (Exception e) {
				j.append(", \"saved\": false, \"save_error\": ").append(quote(e.getClass().getSimpleName() + ": " + e.getMessage()));
			}
			if (!doc.getSimulations().isEmpty()) {
				Simulation sim = doc.getSimulations().get(0);
				seed(sim.getOptions(), 1);
				if (!hasIds(file))
					j.append(", \"motors_copied\": ").append(ownMotors(doc, sim));
				// the apogee is what is compared: a flight that sits on the pad (a stage that leaves at
				// launch) need not run to the design's maximum time
				sim.getOptions().setMaxSimulationTime(Math.min(sim.getOptions().getMaxSimulationTime(), 300));
				String error = null;
				try {
					sim.simulate();
				} catch (Exception e) {
					error = e.getClass().getSimpleName() + ": " + e.getMessage();
				}
				FlightData fd = sim.getSimulatedData();
				j.append(", \"sim_error\": ").append(quote(error));
				if (fd != null) {
					j.append(", \"apogee_m\": ").append(number(fd.getMaxAltitude()));
					j.append(", \"max_velocity_mps\": ").append(number(fd.getMaxVelocity()));
					j.append(", \"time_to_apogee_s\": ").append(number(fd.getTimeToApogee()));
					j.append(", \"flight_time_s\": ").append(number(fd.getFlightTime()));
					j.append(", \"events\": [");
					first = true;
					if (fd.getBranchCount() > 0) {
						for (FlightEvent e : fd.getBranch(0).getEvents()) {
							j.append(first ? "" : ", ").append(quote(e.getType().name()));
							first = false;
						}
					}
					j.append("], \"branches\": ").append(fd.getBranchCount());
					if (fd.getBranchCount() > 0) {
						FlightDataBranch b = fd.getBranch(0);
						java.util.List<Double> x = b.get(info.openrocket.core.simulation.FlightDataType.TYPE_POSITION_X);
						java.util.List<Double> y = b.get(info.openrocket.core.simulation.FlightDataType.TYPE_POSITION_Y);
						if (x != null && !x.isEmpty()) {
							j.append(", \"landing_x_m\": ").append(number(x.get(x.size() - 1)));
							j.append(", \"landing_y_m\": ").append(number(y.get(y.size() - 1)));
						}
					}
				}
				j.append(", \"sim_warnings\": [");
				first = true;
				if (fd != null)
					for (Warning w : fd.getWarningSet()) {
						j.append(first ? "" : ", ").append(quote(w.toString()));
						first = false;
					}
				j.append("]");
			}
			System.out.println(j.append("}"));
		}
		System.exit(0);
	}
}
