package org.netconsole.sim;

import java.util.SplittableRandom;

/**
 * Deterministic random streams: one independent stream per named concern (sensor noise, gait,
 * network, ...), so that changing how one concern draws numbers never changes another's output,
 * and the same seed gives byte-identical results (raw and extremum runs share sensor samples).
 * The simulator uses StrictMath for transcendental functions, so the output does not depend on the
 * JVM's intrinsics either.
 */
public final class Rng {
    private final SplittableRandom random;

    private Rng(SplittableRandom random) {
        this.random = random;
    }

    /** The stream called {@code name} of the simulation seeded with {@code seed}. */
    public static Rng stream(long seed, String name) {
        long h = 0xcbf29ce484222325L; // FNV-1a, fixed across JVMs
        for (int i = 0; i < name.length(); i++) {
            h ^= name.charAt(i);
            h *= 0x100000001b3L;
        }
        return new Rng(new SplittableRandom(seed * 0x9E3779B97F4A7C15L ^ h));
    }

    public double uniform() {
        return random.nextDouble();
    }

    public double uniform(double lo, double hi) {
        return lo + (hi - lo) * random.nextDouble();
    }

    /** Standard normal (Box-Muller on our own uniforms, so it does not depend on the JDK's algorithm). */
    public double gaussian() {
        double u1 = random.nextDouble();
        double u2 = random.nextDouble();
        return Math.sqrt(-2 * StrictMath.log(1 - u1)) * StrictMath.cos(2 * Math.PI * u2);
    }

    public double gaussian(double mean, double sd) {
        return mean + sd * gaussian();
    }

    public boolean chance(double p) {
        return p > 0 && random.nextDouble() < p;
    }

    public int nextInt(int bound) {
        return random.nextInt(bound);
    }

    public int nextInt(int lo, int hiExclusive) {
        return random.nextInt(lo, hiExclusive);
    }
}
