package org.netconsole.core.dr;

/**
 * The heading rotation (mounting offset) read from a straight walk of known direction, see
 * {@link DeadReckoning#estimateRotation}.
 *
 * @param rotationDeg       the rotation, degrees in [-180, 180)
 * @param standardErrorDeg  its standard error from the scatter of the steps' directions (blocks of
 *                          {@link DeadReckoning#ROTATION_BLOCK_STEPS} steps, so that correlated
 *                          neighbours are not counted as independent); NaN with fewer than two blocks.
 *                          Errors common to every step (the compass calibration's residual at the
 *                          walk's heading) are not in it.
 * @param steps             received steps of the walk that were used
 * @param outliers          of those, steps left out as not pointing along the walk (weight 0)
 * @param scatterDeg        robust per-step scatter (1.4826 median absolute deviation), degrees
 */
public record RotationEstimate(
        double rotationDeg, double standardErrorDeg, int steps, int outliers, double scatterDeg) {}
