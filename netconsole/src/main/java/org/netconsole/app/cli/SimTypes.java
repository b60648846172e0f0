package org.netconsole.app.cli;

import org.netconsole.link.cli.types.ParsingConverter;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.walker.Placement;
import org.netconsole.sim.walker.Subject;

/** Converters for simulate's simulator-only choices (kept out of the shared cli.types: the listener has no simulator). */
final class SimTypes {
    private SimTypes() {}

    static final class ScenarioConverter extends ParsingConverter<ScenarioSpec.Scenario> {
        @Override
        protected ScenarioSpec.Scenario parse(String text) {
            return ScenarioSpec.Scenario.fromId(text);
        }
    }

    static final class LossProfileConverter extends ParsingConverter<LossProfile> {
        @Override
        protected LossProfile parse(String text) {
            return LossProfile.byName(text);
        }
    }

    /** Magnetic environment: none, site or strong. */
    static final class DisturbancesConverter extends ParsingConverter<MagneticDisturbances> {
        @Override
        protected MagneticDisturbances parse(String text) {
            return MagneticDisturbances.fromId(text);
        }
    }

    static final class PlacementConverter extends ParsingConverter<Placement> {
        @Override
        protected Placement parse(String text) {
            return Placement.fromId(text);
        }
    }

    /** Paper Table II subject A, B or C. */
    static final class SubjectConverter extends ParsingConverter<Subject> {
        @Override
        protected Subject parse(String text) {
            return Subject.tableII(text);
        }
    }
}
