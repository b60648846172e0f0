package org.netconsole.sim.walker;

/** Where the NavMote is worn. Both keep the body axes X forward, Y right, Z down. */
public enum Placement {
    /** Middle of the waist, in front (the paper's NavMote, Fig. 6). */
    WAIST("waist"),
    /** On the lower back (lumbar), facing forward. */
    LOWER_BACK("lower-back");

    private final String id;

    Placement(String id) {
        this.id = id;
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
