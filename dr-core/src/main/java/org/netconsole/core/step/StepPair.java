package org.netconsole.core.step;

/**
 * A step as the detector's passes see it: the candidate indices of its maximum and of the minimum that follows it.
 */
record StepPair(int max, int min) {}
