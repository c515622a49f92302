// ORFlights: every stored simulation of each .ork named on the command line, flown by OpenRocket's core
// with seed 1 as OracleBatch flies a mutant (the wind seeded as ORBench seeds it; in a file without
// component ids each mount of one motor gets its own copy, OracleBatch.ownMotors), one tab-separated
// line a flight: file, simulation (from 1), apogee m, max velocity m/s, time to apogee s, flight time s,
// ground-hit velocity m/s, motors copied. tests/data/oracle/openrocket-today.tsv is its answer for
// the v1 designs (how OpenRocket flies them today, with the motors it finds for them now). Written for
// ogive; it only calls OpenRocket's public API.
//
//   javac -cp openrocket-core.jar:lib/* -d . OracleBatch.java ORFlights.java
//   java -cp openrocket-core.jar:lib/*:. ORFlights FILE.ork...
import info.openrocket.core.document.OpenRocketDocument;
import info.openrocket.core.document.Simulation;
import info.openrocket.core.file.GeneralRocketLoader;
import info.openrocket.core.simulation.FlightData;

import java.io.File;

public class ORFlights {
	public static void main(String[] args) throws Exception {
		OracleBatch.startCore();
		for (String path : args) {
			File file = new File(path);
			OpenRocketDocument doc = new GeneralRocketLoader(file).load();
			int i = 0;
			for (Simulation sim : doc.getSimulations()) {
				i++;
				OracleBatch.seed(sim.getOptions(), 1);
				int copied = OracleBatch.hasIds(file) ? 0 : OracleBatch.ownMotors(doc, sim);
				sim.simulate();
				FlightData fd = sim.getSimulatedData();
				System.out.println(file.getName() + "\t" + i + "\t" + fd.getMaxAltitude() + "\t" + fd.getMaxVelocity()
						+ "\t" + fd.getTimeToApogee() + "\t" + fd.getFlightTime() + "\t" + fd.getGroundHitVelocity()
						+ "\t" + copied);
			}
		}
		System.exit(0);
	}
}
