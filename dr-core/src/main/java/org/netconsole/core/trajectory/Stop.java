package org.netconsole.core.trajectory;

/** A pause between two steps: no distance. Times in seconds since the session started. */
public record Stop(double startS, double endS) {
    public double durationS() {
        return endS - startS;
    }
}
