package org.netconsole.core.dr;

import org.netconsole.core.disturbance.DisturbanceReport;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;

/**
 * One session reconstructed with one set of parameters.
 *
 * @param session          the cached expensive stages (reassembly report, steps, calibration walk)
 * @param params           the resolved knobs used for {@code trajectory}
 * @param calibrationNote  how the calibration was chosen, e.g. why AUTO fell back to none
 * @param disturbances     the magnetically disturbed stretches of {@code trajectory}
 */
public record SessionResult(
        PreparedSession session,
        TrajectoryParams params,
        Trajectory trajectory,
        String calibrationNote,
        DisturbanceReport disturbances) {
    /** With the disturbances worked out again for these knobs (one more run of steps 3-6). */
    public SessionResult(
            PreparedSession session, TrajectoryParams params, Trajectory trajectory, String calibrationNote) {
        this(session, params, trajectory, calibrationNote, session.table().disturbances(params));
    }

    public CompassCalibration calibration() {
        return params.calibration();
    }
}
