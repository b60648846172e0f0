package org.netconsole.core.msg;

/** The range check of values that are not one field of the layouts (a sample's channels, named together). */
final class Bytes {
    private Bytes() {}

    static void check(String name, long v, long min, long max) {
        if (v < min || v > max) {
            throw new IllegalArgumentException(name + " " + v + " is outside " + min + ".." + max);
        }
    }
}
