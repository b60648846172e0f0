package org.netconsole.maps.matching;

import java.awt.image.BufferedImage;
import java.util.BitSet;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.PixelPoint;
import org.netconsole.maps.PixelTransform;

/**
 * Which places of a map a person can walk: every image pixel classed walkable or wall, queried in
 * local metres. Walls are the dark pixels (luminance below a threshold), which fits both the bundled
 * plans (walls drawn near-black) and scanned floor plans (black lines on white paper); door gaps are
 * then walkable by construction. Outside the image counts as walkable (nothing known there).
 * Immutable after construction; safe to share between threads.
 */
public final class WalkableMask {

    /** Default wall threshold: below 35% luminance. Bundled plans draw walls at about 15%. */
    public static final double DEFAULT_WALL_LUMINANCE = 0.35;

    private final int width;
    private final int height;
    private final BitSet wall;
    private final PixelTransform transform;
    private final double sampleM;

    private WalkableMask(int width, int height, BitSet wall, PixelTransform transform) {
        this.width = width;
        this.height = height;
        this.wall = wall;
        this.transform = transform;
        // sample segments every half pixel so a wall one pixel thick is never stepped over
        this.sampleM = 0.5 * Math.min(transform.metresPerPixelX(), transform.metresPerPixelY());
    }

    /** Classes every pixel of {@code image}: luminance (Rec. 709) below {@code wallLuminance} is wall. */
    public static WalkableMask fromImage(BufferedImage image, PixelTransform transform, double wallLuminance) {
        int w = image.getWidth(), h = image.getHeight();
        BitSet wall = new BitSet(w * h);
        int[] row = new int[w];
        for (int y = 0; y < h; y++) {
            image.getRGB(0, y, w, 1, row, 0, w);
            for (int x = 0; x < w; x++) {
                int rgb = row[x];
                double alpha = ((rgb >>> 24) & 0xff) / 255.0;
                double lum =
                        (0.2126 * ((rgb >> 16) & 0xff) + 0.7152 * ((rgb >> 8) & 0xff) + 0.0722 * (rgb & 0xff)) / 255.0;
                if (alpha > 0.5 && lum < wallLuminance) {
                    wall.set(y * w + x);
                }
            }
        }
        return new WalkableMask(w, h, wall, transform);
    }

    public static WalkableMask fromImage(BufferedImage image, PixelTransform transform) {
        return fromImage(image, transform, DEFAULT_WALL_LUMINANCE);
    }

    public boolean walkable(LocalPoint p) {
        return walkable(p.east(), p.north());
    }

    public boolean walkable(double east, double north) {
        PixelPoint px = transform.toPixel(east, north);
        int x = (int) Math.floor(px.x()), y = (int) Math.floor(px.y());
        if (x < 0 || y < 0 || x >= width || y >= height) {
            return true;
        }
        return !wall.get(y * width + x);
    }

    /** True when the straight walk from a to b touches no wall pixel. */
    public boolean clear(double e0, double n0, double e1, double n1) {
        double d = Math.hypot(e1 - e0, n1 - n0);
        int samples = Math.max(1, (int) Math.ceil(d / sampleM));
        for (int i = 0; i <= samples; i++) {
            double f = (double) i / samples;
            if (!walkable(e0 + f * (e1 - e0), n0 + f * (n1 - n0))) {
                return false;
            }
        }
        return true;
    }

    /**
     * Walkable places reachable from {@code from} without crossing a wall, within {@code radiusM}
     * of walking (breadth-first over pixels, 8-connected; distance counted in pixel steps, so a
     * little longer than the true geodesic on diagonals). Returns pixel centres in local metres,
     * every {@code stridePx}-th pixel in each axis; empty when {@code from} is in a wall or outside
     * the image.
     */
    public java.util.List<LocalPoint> reachable(LocalPoint from, double radiusM, int stridePx) {
        java.util.List<LocalPoint> out = new java.util.ArrayList<>();
        PixelPoint p0 = transform.toPixel(from);
        int x0 = (int) Math.floor(p0.x()), y0 = (int) Math.floor(p0.y());
        if (x0 < 0 || y0 < 0 || x0 >= width || y0 >= height || wall.get(y0 * width + x0)) {
            return out;
        }
        int maxSteps = (int) Math.ceil(radiusM / Math.min(transform.metresPerPixelX(), transform.metresPerPixelY()));
        java.util.HashMap<Integer, Integer> dist = new java.util.HashMap<>();
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        int start = y0 * width + x0;
        dist.put(start, 0);
        queue.add(start);
        while (!queue.isEmpty()) {
            int cur = queue.poll();
            int cx = cur % width, cy = cur / width, d = dist.get(cur);
            if (cx % stridePx == 0 && cy % stridePx == 0) {
                out.add(transform.toLocal(cx + 0.5, cy + 0.5));
            }
            if (d >= maxSteps) {
                continue;
            }
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    int nx = cx + dx, ny = cy + dy;
                    if ((dx != 0 || dy != 0) && nx >= 0 && ny >= 0 && nx < width && ny < height) {
                        int idx = ny * width + nx;
                        if (!wall.get(idx) && !dist.containsKey(idx)) {
                            dist.put(idx, d + 1);
                            queue.add(idx);
                        }
                    }
                }
            }
        }
        return out;
    }

    /**
     * The same mask without the small dark blobs a scanned plan has besides walls (room names,
     * dimensions, furniture symbols): every 8-connected wall component whose bounding box fits in
     * {@code maxSizeM} x {@code maxSizeM} becomes walkable. Walls are long, so they survive any
     * size below a room's width; 0.6 m removes lettering up to about that height, as long as the
     * letters do not touch (a run of touching letters is one long blob and stays a wall).
     */
    public WalkableMask withoutSpecks(double maxSizeM) {
        int maxPx = (int) Math.ceil(maxSizeM / Math.min(transform.metresPerPixelX(), transform.metresPerPixelY()));
        BitSet out = (BitSet) wall.clone();
        BitSet seen = new BitSet(width * height);
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        java.util.List<Integer> comp = new java.util.ArrayList<>();
        for (int start = wall.nextSetBit(0); start >= 0; start = wall.nextSetBit(start + 1)) {
            if (seen.get(start)) {
                continue;
            }
            comp.clear();
            queue.add(start);
            seen.set(start);
            int minX = Integer.MAX_VALUE, minY = Integer.MAX_VALUE, maxX = -1, maxY = -1;
            while (!queue.isEmpty()) {
                int cur = queue.poll();
                comp.add(cur);
                int cx = cur % width, cy = cur / width;
                minX = Math.min(minX, cx);
                maxX = Math.max(maxX, cx);
                minY = Math.min(minY, cy);
                maxY = Math.max(maxY, cy);
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int nx = cx + dx, ny = cy + dy;
                        if (nx >= 0 && ny >= 0 && nx < width && ny < height) {
                            int idx = ny * width + nx;
                            if (wall.get(idx) && !seen.get(idx)) {
                                seen.set(idx);
                                queue.add(idx);
                            }
                        }
                    }
                }
            }
            if (maxX - minX < maxPx && maxY - minY < maxPx) {
                for (int idx : comp) {
                    out.clear(idx);
                }
            }
        }
        return new WalkableMask(width, height, out, transform);
    }

    /** Share of the image classed wall, a sanity check for the threshold (a plan is mostly walkable). */
    public double wallShare() {
        return (double) wall.cardinality() / ((long) width * height);
    }
}
