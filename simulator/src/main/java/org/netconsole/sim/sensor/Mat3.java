package org.netconsole.sim.sensor;

/**
 * A 3x3 matrix, row-major. Rotations use the aerospace ZYX convention: a frame with yaw psi
 * (clockwise from north seen from above), pitch theta (nose up positive) and roll phi (right side
 * down positive) relative to NED has {@code R = Rz(psi) Ry(theta) Rx(phi)}; R maps body vectors to
 * NED and its transpose maps NED vectors into the body.
 */
public record Mat3(
        double m00, double m01, double m02, double m10, double m11, double m12, double m20, double m21, double m22) {
    public static final Mat3 IDENTITY = new Mat3(1, 0, 0, 0, 1, 0, 0, 0, 1);

    public static Mat3 rotZ(double a) {
        double c = StrictMath.cos(a);
        double s = StrictMath.sin(a);
        return new Mat3(c, -s, 0, s, c, 0, 0, 0, 1);
    }

    public static Mat3 rotY(double a) {
        double c = StrictMath.cos(a);
        double s = StrictMath.sin(a);
        return new Mat3(c, 0, s, 0, 1, 0, -s, 0, c);
    }

    public static Mat3 rotX(double a) {
        double c = StrictMath.cos(a);
        double s = StrictMath.sin(a);
        return new Mat3(1, 0, 0, 0, c, -s, 0, s, c);
    }

    /** Body-to-NED rotation for yaw, pitch, roll in radians (ZYX). */
    public static Mat3 fromEuler(double yaw, double pitch, double roll) {
        return rotZ(yaw).times(rotY(pitch)).times(rotX(roll));
    }

    public static Mat3 of(double[][] m) {
        return new Mat3(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
    }

    public Mat3 times(Mat3 o) {
        return new Mat3(
                m00 * o.m00 + m01 * o.m10 + m02 * o.m20,
                m00 * o.m01 + m01 * o.m11 + m02 * o.m21,
                m00 * o.m02 + m01 * o.m12 + m02 * o.m22,
                m10 * o.m00 + m11 * o.m10 + m12 * o.m20,
                m10 * o.m01 + m11 * o.m11 + m12 * o.m21,
                m10 * o.m02 + m11 * o.m12 + m12 * o.m22,
                m20 * o.m00 + m21 * o.m10 + m22 * o.m20,
                m20 * o.m01 + m21 * o.m11 + m22 * o.m21,
                m20 * o.m02 + m21 * o.m12 + m22 * o.m22);
    }

    public Vec3 times(Vec3 v) {
        return new Vec3(
                m00 * v.x() + m01 * v.y() + m02 * v.z(),
                m10 * v.x() + m11 * v.y() + m12 * v.z(),
                m20 * v.x() + m21 * v.y() + m22 * v.z());
    }

    /** Transpose times v: for a rotation, NED to body. */
    public Vec3 transposeTimes(Vec3 v) {
        return new Vec3(
                m00 * v.x() + m10 * v.y() + m20 * v.z(),
                m01 * v.x() + m11 * v.y() + m21 * v.z(),
                m02 * v.x() + m12 * v.y() + m22 * v.z());
    }

    public Mat3 transpose() {
        return new Mat3(m00, m10, m20, m01, m11, m21, m02, m12, m22);
    }

    public double[][] toArray() {
        return new double[][] {{m00, m01, m02}, {m10, m11, m12}, {m20, m21, m22}};
    }
}
