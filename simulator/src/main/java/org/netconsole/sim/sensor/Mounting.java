package org.netconsole.sim.sensor;

/**
 * How the NavMote sits on the body: the sensor frame is the body frame rotated by yaw, then pitch,
 * then roll (ZYX). A yaw offset of +2 deg means the sensor X axis points 2 deg clockwise (right) of
 * the walking direction, so the heading of travel is the sensor azimuth minus 2 deg
 * ({@link #headingCorrectionDeg()}).
 */
public record Mounting(double yawDeg, double pitchDeg, double rollDeg) {
    public Mat3 bodyToSensor() {
        return Mat3.fromEuler(Math.toRadians(yawDeg), Math.toRadians(pitchDeg), Math.toRadians(rollDeg));
    }

    /** What to add to the tilt-compensated sensor azimuth to get the heading of travel. */
    public double headingCorrectionDeg() {
        return -yawDeg;
    }
}
