package org.netconsole.sim.site;

/**
 * A standard 400 m athletics track, lane 1 measurement line (IAAF Track and Field Facilities
 * Manual: straights 84.39 m, bend radius 36.50 m at the kerb, measured 0.30 m out = 36.80 m,
 * so 2*84.39 + 2*pi*36.80 = 399.99 m per lap).
 *
 * <p>Placement: the home straight runs from west to east along the south side, starting at
 * {@code homeStraightStart}; laps are run anticlockwise seen from above (inside on the left),
 * as in competition: east along the home straight, north round the east bend, west along the back
 * straight, south round the west bend back to the start.
 */
public record StadiumTrack(Vec2 homeStraightStart, double straightM, double radiusM) {
    public static final double IAAF_STRAIGHT_M = 84.39;
    public static final double IAAF_LANE1_RADIUS_M = 36.80;

    public static StadiumTrack iaaf(Vec2 homeStraightStart) {
        return new StadiumTrack(homeStraightStart, IAAF_STRAIGHT_M, IAAF_LANE1_RADIUS_M);
    }

    public double lapLengthM() {
        return 2 * straightM + 2 * Math.PI * radiusM;
    }

    /** Centre of the east bend. */
    public Vec2 eastBendCentre() {
        return homeStraightStart.plus(new Vec2(straightM, radiusM));
    }

    /** Centre of the west bend. */
    public Vec2 westBendCentre() {
        return homeStraightStart.plus(new Vec2(0, radiusM));
    }

    /** One lap from the start of the home straight, heading east, anticlockwise (left turns). */
    public Path lap() {
        return Path.from(homeStraightStart, 90)
                .straight(straightM)
                .arc(radiusM, -180)
                .straight(straightM)
                .arc(radiusM, -180)
                .build();
    }

    /** {@code laps} consecutive laps. */
    public Path laps(int laps) {
        if (laps < 1) {
            throw new IllegalArgumentException("laps must be at least 1");
        }
        Path.Builder b = Path.from(homeStraightStart, 90);
        for (int i = 0; i < laps; i++) {
            b.straight(straightM).arc(radiusM, -180).straight(straightM).arc(radiusM, -180);
        }
        return b.build();
    }
}
