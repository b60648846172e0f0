package org.netconsole.app.cli;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.dr.Plausibility;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.ControlPointArg;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.matching.ControlPoint;

/** {@code process --control-point}: the values as the map matcher takes them, and each checked against the session. */
final class ControlPoints {
    private ControlPoints() {}

    /** The --control-point values as the matcher takes them. */
    static List<ControlPoint> of(List<ControlPointArg> values) {
        List<ControlPoint> cps = new ArrayList<>();
        for (ControlPointArg v : values) {
            cps.add(new ControlPoint(
                    v.text(),
                    v.timeS(),
                    new LocalPoint(v.place().east(), v.place().north())));
        }
        return cps;
    }

    /** A control point outside the session (after its last line) cannot be matched to the walk: refused. */
    static void checkInside(List<ControlPoint> cps, PreparedSession s) {
        if (cps.isEmpty()) {
            return; // the session's end is a pass over its lines, on the plain run's critical path
        }
        double end = Plausibility.sessionEndS(s);
        for (ControlPoint c : cps) {
            Plausibility.timeInSession(c.timeS(), end)
                    .filter(Plausibility.Finding::impossible)
                    .ifPresent(f -> {
                        throw new Cli.UserException("--control-point " + c.label() + " (session "
                                + s.key().label() + "): " + f.message());
                    });
        }
    }
}
