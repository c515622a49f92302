// DbOrder: the motors of OpenRocket's shipped database in the order its lookups find them (its motor
// sets in order, each set's motors in order), one line each: digest, manufacturer, designation,
// tab-separated. OpenRocket's file loader takes the first match in this order for a design that names
// a motor without its digest; tools/make-motordb.c ranks the shipped database's motors by the order it
// works out from OpenRocket's list, and the test make-motordb-openrocket-order holds that to this
// program's answer (tests/data/motors/openrocket-order.tsv). Written for ogive; it only calls
// OpenRocket's public API.
//
//   javac -cp openrocket-core.jar:lib/* -d . DbOrder.java
//   java -cp openrocket-core.jar:lib/*:. DbOrder > tests/data/motors/openrocket-order.tsv
import com.google.inject.AbstractModule;
import info.openrocket.core.database.ComponentPresetDao;
import info.openrocket.core.database.ComponentPresetDatabase;
import info.openrocket.core.database.motor.ThrustCurveMotorSet;
import info.openrocket.core.database.motor.ThrustCurveMotorSetDatabase;
import info.openrocket.core.motor.ThrustCurveMotor;
import info.openrocket.core.plugin.PluginModule;
import info.openrocket.core.startup.Application;
import info.openrocket.core.startup.OpenRocketCore;

import java.util.Locale;

public class DbOrder {
	public static void main(String[] args) throws Exception {
		Locale.setDefault(Locale.US);
		OpenRocketCore.initialize(new PluginModule(), new AbstractModule() {
			@Override
			protected void configure() {
				bind(ComponentPresetDao.class).to(ComponentPresetDatabase.class);
			}
		});
		ThrustCurveMotorSetDatabase db = (ThrustCurveMotorSetDatabase) Application.getMotorSetDatabase();
		StringBuilder out = new StringBuilder();
		for (ThrustCurveMotorSet set : db.getMotorSets())
			for (ThrustCurveMotor m : set.getMotors())
				out.append(m.getDigest()).append('\t').append(m.getManufacturer().getSimpleName()).append('\t')
						.append(m.getDesignation()).append('\n');
		System.out.print(out);
		System.exit(0);
	}
}
