package org.netconsole.sim.site;

import java.util.List;
import java.util.Optional;

/**
 * A place where a field test happens: its deployment, the features a map shows, and the bounds.
 * Everything is in metres east/north of the deployment origin, the same frame as the NetMote grid,
 * TELEMETRY positions (in decimetres) and the ground truth, so a map drawn from these records lines
 * up with the simulated data.
 */
public record Site(
        String name,
        Rect bounds,
        Deployment deployment,
        Optional<StadiumTrack> track,
        Optional<Building> building,
        List<Rect> openAreas,
        List<MagneticAnomaly> anomalies) {
    public Site {
        openAreas = List.copyOf(openAreas);
        anomalies = List.copyOf(anomalies);
    }
}
