package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/** Candidate extrema for the step-detection tests: one extremum, and a subject standing. */
final class StepFixtures {
    private StepFixtures() {}

    /** An extremum with the field of a level heading, no forward acceleration. */
    static Extremum ext(boolean max, int tick, double az, double ay) {
        return new Extremum(max, tick, tick, 0, ay, az, 20, 0, 45);
    }

    /** Standing from tick {@code from} to {@code to}: the 8-sample mean wandering about 2 mg rms, no sway. */
    static List<Extremum> standing(int from, int to, long seed) {
        Random rnd = new Random(seed);
        List<Extremum> out = new ArrayList<>();
        boolean max = true;
        for (int t = from; t < to; t += 2 + rnd.nextInt(3)) {
            out.add(ext(max, t, Extremum.G + (max ? 1 : -1) * Math.abs(0.02 * rnd.nextGaussian()), 0));
            max = !max;
        }
        return out;
    }
}
