package org.netconsole.app.cli;

import org.netconsole.core.dr.Plausibility;
import org.netconsole.link.cli.types.Numbers;
import picocli.CommandLine.Option;

/** {@code --inclination}: the site's magnetic dip, for the commands that prepare a session (a picocli mixin). */
public final class InclinationOption {
    @Option(
            names = "--inclination",
            paramLabel = "DEG",
            converter = Numbers.Inclination.class,
            description = "the site's magnetic inclination (dip, degrees, -90..90, negative south of the magnetic "
                    + "equator; NOAA's calculator gives it beside the declination): the body's iron turned by the "
                    + "trunk's lean is then taken out of a calibration circle walked one way (default: not known, "
                    + "not taken out)")
    Double degrees;

    /** The inclination given, degrees; NaN when not given. */
    public double deg() {
        if (degrees == null) {
            return Double.NaN;
        }
        DrOptions.refuse("--inclination", Plausibility.inclination(degrees));
        return degrees;
    }

    public boolean given() {
        return degrees != null;
    }
}
