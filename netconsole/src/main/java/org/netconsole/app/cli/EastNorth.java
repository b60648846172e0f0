package org.netconsole.app.cli;

import org.netconsole.app.Cli;

/** "E,N" in local metres as the CLI takes it (--start, --points, --control-point). */
public record EastNorth(double east, double north) {

    /**
     * Parses {@code text}; {@code what} names the option for the one-line error, e.g. "--start".
     *
     * @throws Cli.UserException unless two finite numbers separated by a comma
     */
    public static EastNorth parse(String what, String text) {
        String[] p = text.split(",");
        try {
            if (p.length == 2) {
                double e = Double.parseDouble(p[0].trim());
                double n = Double.parseDouble(p[1].trim());
                if (Double.isFinite(e) && Double.isFinite(n)) {
                    return new EastNorth(e, n);
                }
            }
        } catch (NumberFormatException ex) {
            // the message below says what is expected
        }
        throw new Cli.UserException(what + " needs E,N in metres east,north, e.g. 12.5,-3, not '" + text.trim() + "'");
    }
}
