package org.netconsole.sim.site;

/** A local magnetic field source near the walk: its field at a point of the ground, added to the Earth's. */
public sealed interface LocalField permits MagneticAnomaly, MagneticDipole {
    /** The perturbation at ground position p (the sensor at waist height), {north, east, down} uT. */
    double[] at(Vec2 p);
}
