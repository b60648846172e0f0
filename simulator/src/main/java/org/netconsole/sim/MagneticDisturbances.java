package org.netconsole.sim;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.sim.sensor.EarthField;
import org.netconsole.sim.sensor.Vec3;
import org.netconsole.sim.site.MagneticDipole;
import org.netconsole.sim.site.Path;
import org.netconsole.sim.site.Vec2;

/**
 * The magnetic environment of a run beyond the Earth field (a scenario option, {@code simulate
 * --disturbances}): the site's own mild steel (fire doors, radiators: a few uT, {@code Sites}) or not, and
 * strong local sources ({@link MagneticDipole}) along the walk, such as real buildings have: steel
 * columns, radiators, elevators, cabinets, passed at a metre or two, taking the total field anywhere
 * between about 15 and 85 uT and its dip by tens of degrees within a few metres.
 *
 * @param siteSteel whether the site's own anomalies are there (the default)
 * @param alongWalk strong sources drawn along the walk from the seed ({@link #alongPath})
 * @param dipoles   strong sources placed by hand (tests)
 */
public record MagneticDisturbances(boolean siteSteel, boolean alongWalk, List<MagneticDipole> dipoles) {
    /** The default: the site's own steel, nothing added. */
    public static final MagneticDisturbances SITE = new MagneticDisturbances(true, false, List.of());
    /** The Earth field alone, not even the site's steel. */
    public static final MagneticDisturbances NONE = new MagneticDisturbances(false, false, List.of());
    /** The site's steel and strong sources along the walk, drawn from the seed. */
    public static final MagneticDisturbances STRONG = new MagneticDisturbances(true, true, List.of());

    /** Strongest perturbation a source makes where the walk passes it, uT (real walks: 16-85 uT total). */
    static final double MAX_PEAK_UT = 35;
    /** Weakest, uT. */
    static final double MIN_PEAK_UT = 6;

    public MagneticDisturbances {
        dipoles = List.copyOf(dipoles);
    }

    /** The site's steel and these sources. */
    public static MagneticDisturbances with(List<MagneticDipole> dipoles) {
        return new MagneticDisturbances(true, false, dipoles);
    }

    /** {@code none}, {@code site} or {@code strong} (the CLI's names). */
    public static MagneticDisturbances fromId(String id) {
        return switch (id.toLowerCase(java.util.Locale.ROOT)) {
            case "none" -> NONE;
            case "site" -> SITE;
            case "strong" -> STRONG;
            default ->
                throw new IllegalArgumentException("unknown disturbances '" + id + "' (expected none, site or strong)");
        };
    }

    /**
     * Strong sources along {@code path} from {@code fromS} to {@code toS} (the walk after its calibration
     * circle), drawn from {@code rng}: one every 10 to 25 m, beside the path (0.6 to 1.4 m from it
     * horizontally, 0 to 2.4 m high: floor slabs, radiators, columns, ceiling beams), each strong enough to
     * perturb the field by {@value #MIN_PEAK_UT} to {@value #MAX_PEAK_UT} uT where the walk passes closest.
     * Steel is magnetised by the Earth field it stands in (induced, along it) and by its past (remanent, any
     * direction): the moment's direction is a mix of the two. And one steel-framed {@link #wall} somewhere along
     * the walk.
     */
    public static List<MagneticDipole> alongPath(Path path, double fromS, double toS, EarthField earth, Rng rng) {
        List<MagneticDipole> out = new ArrayList<>();
        Vec3 b = earth.ned();
        double bn = StrictMath.sqrt(b.x() * b.x() + b.y() * b.y() + b.z() * b.z());
        for (double s = fromS + rng.uniform(5, 15); s < toS - 3; s += rng.uniform(10, 25)) {
            Vec2 p = path.pointAt(s);
            double h = Math.toRadians(path.headingAt(s));
            double side = (rng.chance(0.5) ? 1 : -1) * rng.uniform(0.6, 1.4);
            // right of the walking direction (east cos h, north -sin h), or left
            Vec2 at = p.plus(new Vec2(StrictMath.cos(h) * side, -StrictMath.sin(h) * side));
            double height = rng.uniform(0, 2.4);
            double peak = rng.uniform(MIN_PEAK_UT, MAX_PEAK_UT);
            double[] u = {rng.gaussian(), rng.gaussian(), rng.gaussian()};
            double un = StrictMath.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
            double mn = 0.6 * b.x() / bn + 0.8 * u[0] / un;
            double me = 0.6 * b.y() / bn + 0.8 * u[1] / un;
            double md = 0.6 * b.z() / bn + 0.8 * u[2] / un;
            double mm = StrictMath.sqrt(mn * mn + me * me + md * md);
            MagneticDipole unit = new MagneticDipole(at, height, mn / mm, me / mm, md / mm);
            // scaled so that its strongest field anywhere on the walk (the path may turn towards it) is the peak
            double most = peakOnPath(unit, path, fromS, toS);
            if (most > 0) {
                double k = peak / most;
                out.add(new MagneticDipole(at, height, k * mn / mm, k * me / mm, k * md / mm));
            }
        }
        out.addAll(wall(path, fromS, toS, rng));
        return out;
    }

    /**
     * One steel-framed wall beside the walk (reinforced concrete, a row of steel cabinets or radiators, an
     * elevator bank): {@value #WALL_MIN_M}-{@value #WALL_MAX_M} m of it, 1.0-1.5 m to one side, as a row of dipoles
     * a metre apart magnetised alike (across the wall, tilted), so that along it the compass is turned the same
     * way for many steps instead of swinging to and fro past one object: {@value #WALL_MIN_UT}-{@value #WALL_MAX_UT}
     * uT of field at the walk. None on a walk too short for it.
     */
    static List<MagneticDipole> wall(Path path, double fromS, double toS, Rng rng) {
        double len = rng.uniform(WALL_MIN_M, WALL_MAX_M);
        List<MagneticDipole> out = new ArrayList<>();
        if (toS - fromS < len + 20) {
            return out;
        }
        double s0 = rng.uniform(fromS + 10, toS - 10 - len);
        double side = (rng.chance(0.5) ? 1 : -1) * rng.uniform(1.0, 1.5);
        double tilt = rng.uniform(-1, 1);
        double peak = rng.uniform(WALL_MIN_UT, WALL_MAX_UT);
        List<MagneticDipole> unit = new ArrayList<>();
        for (double s = s0; s <= s0 + len; s += 1.0) {
            Vec2 p = path.pointAt(s);
            double h = Math.toRadians(path.headingAt(s));
            // across the walk (towards it or away), and up or down a little
            double ce = StrictMath.cos(h);
            double cn = -StrictMath.sin(h);
            Vec2 at = p.plus(new Vec2(ce * side, cn * side));
            unit.add(new MagneticDipole(at, MagneticDipole.SENSOR_HEIGHT_M, cn, ce, tilt));
        }
        double most = 0;
        for (double s = fromS; s <= toS; s += 0.1) {
            double[] b = new double[3];
            for (MagneticDipole d : unit) {
                double[] f = d.at(path.pointAt(s));
                b[0] += f[0];
                b[1] += f[1];
                b[2] += f[2];
            }
            most = Math.max(most, StrictMath.sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]));
        }
        double k = most > 0 ? peak / most : 0;
        for (MagneticDipole d : unit) {
            out.add(new MagneticDipole(d.position(), d.heightM(), k * d.northAm2(), k * d.eastAm2(), k * d.downAm2()));
        }
        return out;
    }

    static final double WALL_MIN_M = 10;
    static final double WALL_MAX_M = 16;
    static final double WALL_MIN_UT = 8;
    static final double WALL_MAX_UT = 16;

    /** The largest |B| of {@code d} along the path between fromS and toS, sampled every 10 cm, uT. */
    static double peakOnPath(MagneticDipole d, Path path, double fromS, double toS) {
        double most = 0;
        for (double s = fromS; s <= toS; s += 0.1) {
            double[] f = d.at(path.pointAt(s));
            most = Math.max(most, StrictMath.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
        }
        return most;
    }
}
