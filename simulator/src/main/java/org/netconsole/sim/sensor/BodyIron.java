package org.netconsole.sim.sensor;

import org.netconsole.sim.Rng;

/**
 * Magnetic distortion that moves with the sensor (mote electronics, the 9-V battery, a belt buckle):
 * {@code measured = softIron * trueField + hardIron}, in the sensor frame, uT. This is what turns the
 * paper's Hx/Hy circle into the shifted ellipse of Fig. 13.
 */
public record BodyIron(Vec3 hardIronUt, Mat3 softIron) {

    public static BodyIron none() {
        return new BodyIron(Vec3.ZERO, Mat3.IDENTITY);
    }

    /**
     * A typical distortion: hard iron of about 2 uT per axis (against a ~21 uT horizontal field that is
     * a heading error of several degrees, the scale of the paper's 6.8 deg uncalibrated error) and a
     * symmetric soft-iron matrix within a few per cent of identity.
     */
    public static BodyIron typical(Rng rng) {
        Vec3 hard = new Vec3(rng.gaussian(0, 1.5), rng.gaussian(0, 1.5), rng.gaussian(0, 1.5));
        double sxx = 1 + rng.gaussian(0, 0.03);
        double syy = 1 + rng.gaussian(0, 0.03);
        double szz = 1 + rng.gaussian(0, 0.03);
        double sxy = rng.gaussian(0, 0.015);
        double sxz = rng.gaussian(0, 0.01);
        double syz = rng.gaussian(0, 0.01);
        return new BodyIron(hard, new Mat3(sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz));
    }

    public Vec3 apply(Vec3 field) {
        return softIron.times(field).plus(hardIronUt);
    }
}
