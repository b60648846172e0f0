package org.netconsole.sim.site;

/**
 * A local disturbance of the Earth field by steel (a fire door, a radiator, a reinforced column):
 * {@code perturbationUt} (north, east, down, uT) at {@code centre}, fading with distance as
 * exp(-d^2 / (2 sigma^2)). Indoors, deviations of several uT within a metre or two of such objects
 * are common; this is why the paper finds indoor navigation good only where the building "is not
 * hostile to the NavMote in terms of magnetic disturbances".
 */
public record MagneticAnomaly(Vec2 centre, double northUt, double eastUt, double downUt, double sigmaM)
        implements LocalField {
    public MagneticAnomaly {
        if (!(sigmaM > 0)) {
            throw new IllegalArgumentException("anomaly extent must be positive");
        }
    }

    /** The perturbation at p as {north, east, down} uT. */
    @Override
    public double[] at(Vec2 p) {
        double d2 = Math.pow(p.east() - centre.east(), 2) + Math.pow(p.north() - centre.north(), 2);
        double w = StrictMath.exp(-d2 / (2 * sigmaM * sigmaM));
        return new double[] {northUt * w, eastUt * w, downUt * w};
    }
}
