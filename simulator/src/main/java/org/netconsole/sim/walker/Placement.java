package org.netconsole.sim.walker;

/** Where the NavMote is worn. Both keep the body axes X forward, Y right, Z down. */
public enum Placement {
    /** Middle of the waist, in front (the paper's NavMote, Fig. 6). */
    WAIST("waist", 0.12),
    /** On the lower back (lumbar), facing forward. */
    LOWER_BACK("lower-back", -0.10);

    private final String id;
    private final double leverArmM;

    Placement(String id, double leverArmM) {
        this.id = id;
        this.leverArmM = leverArmM;
    }

    /**
     * How far the sensor sits in front of (positive) or behind the trunk's vertical axis of
     * rotation: about half the depth of the abdomen (~0.12 m) at the front of the waist, ~0.10 m
     * behind it on the lower back.
     */
    public double leverArmM() {
        return leverArmM;
    }

    public String id() {
        return id;
    }

    public static Placement fromId(String id) {
        for (Placement p : values()) {
            if (p.id.equalsIgnoreCase(id) || p.name().equalsIgnoreCase(id)) {
                return p;
            }
        }
        throw new IllegalArgumentException("unknown placement '" + id + "' (expected waist or lower-back)");
    }
}
