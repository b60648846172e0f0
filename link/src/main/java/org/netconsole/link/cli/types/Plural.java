package org.netconsole.link.cli.types;

/** "1 line", "2 lines": counts with their noun in the right number, for every line the commands print. */
public final class Plural {
    private Plural() {}

    /** {@code n} and {@code noun}, with an s unless n is 1. */
    public static String of(long n, String noun) {
        return n + " " + (n == 1 ? noun : noun + "s");
    }

    /** {@code n} and the singular or the irregular plural ("copy", "copies"). */
    public static String of(long n, String singular, String plural) {
        return n + " " + (n == 1 ? singular : plural);
    }
}
