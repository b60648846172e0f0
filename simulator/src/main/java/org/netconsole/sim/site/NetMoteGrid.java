package org.netconsole.sim.site;

/**
 * The surveyed NetMote grid of PROTOCOL.md section 3: SerialID {@code id = 100*col + row}
 * (col, row 0..99) sits at {@code origin + (col*spacing, row*spacing)} metres east and north.
 */
public record NetMoteGrid(Vec2 origin, double spacingM) {
    /** Default spacing from PROTOCOL.md section 3. */
    public static final double DEFAULT_SPACING_M = 10.0;

    public NetMoteGrid {
        if (!(spacingM > 0)) {
            throw new IllegalArgumentException("grid spacing must be positive");
        }
    }

    public static NetMoteGrid standard() {
        return new NetMoteGrid(new Vec2(0, 0), DEFAULT_SPACING_M);
    }

    public static int serialId(int col, int row) {
        if (col < 0 || col > 99 || row < 0 || row > 99 || (col == 0 && row == 0)) {
            throw new IllegalArgumentException("no NetMote SerialID for col " + col + ", row " + row);
        }
        return 100 * col + row;
    }

    public static int col(int serialId) {
        return serialId / 100;
    }

    public static int row(int serialId) {
        return serialId % 100;
    }

    public Vec2 position(int serialId) {
        return origin.plus(new Vec2(col(serialId) * spacingM, row(serialId) * spacingM));
    }
}
