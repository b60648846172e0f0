package org.netconsole.app.report;

import java.time.Instant;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.Base64;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.reassembly.SeqRange;

/**
 * Builds the report's HTML: every text is escaped on the way in, every number carries its unit and its
 * exact value in a {@code <data value>} element (so a reader or a test can take the number without
 * parsing the text). Not thread-safe.
 */
final class Html {
    private static final DateTimeFormatter TIME = DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm:ss 'UTC'", Locale.ROOT)
            .withZone(ZoneOffset.UTC);
    /** Between a number and its unit: a no-break space, so "12.3 m" never breaks across lines. */
    static final String NBSP = "\u00a0";

    private final StringBuilder sb = new StringBuilder(1 << 16);

    /** Escapes text for element content and attribute values. */
    static String esc(String s) {
        if (s == null) {
            return "";
        }
        StringBuilder out = new StringBuilder(s.length() + 16);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '&' -> out.append("&amp;");
                case '<' -> out.append("&lt;");
                case '>' -> out.append("&gt;");
                case '"' -> out.append("&quot;");
                case '\'' -> out.append("&#39;");
                default -> {
                    // control characters have no place in a document (a file name can hold them)
                    if (c < 0x20 && c != '\n' && c != '\t' || c == 0x7f) {
                        out.append('\uFFFD');
                    } else {
                        out.append(c);
                    }
                }
            }
        }
        return out.toString();
    }

    /** Appends markup as it is (the caller escaped any text in it). */
    Html raw(String markup) {
        sb.append(markup);
        return this;
    }

    /** Appends escaped text. */
    Html text(String s) {
        sb.append(esc(s));
        return this;
    }

    /** {@code <tag>escaped text</tag>}. */
    Html el(String tag, String text) {
        sb.append('<')
                .append(tag)
                .append('>')
                .append(esc(text))
                .append("</")
                .append(tag.split(" ")[0])
                .append('>');
        return this;
    }

    @Override
    public String toString() {
        return sb.toString();
    }

    /** {@code v} with {@code decimals} decimals and its unit, its exact value in the data element. */
    static String q(double v, int decimals, String unit) {
        if (!Double.isFinite(v)) {
            return "<span class=\"na\">n/a</span>";
        }
        String f = String.format(Locale.ROOT, "%." + decimals + "f", v);
        if (f.matches("-0(\\.0*)?")) {
            f = f.substring(1); // no "-0.0"
        }
        // a dimensionless number (K, a scale factor) says so in its class, so a check can tell it from a unit left out
        return "<data " + (unit.isEmpty() ? "class=\"unitless\" " : "") + "value=\"" + v + "\">"
                + f.replace("-", "\u2212") + (unit.isEmpty() ? "" : NBSP + esc(unit)) + "</data>";
    }

    /** {@code q} with an id, for the values a reader is most likely to look up. */
    static String q(String id, double v, int decimals, String unit) {
        return q(v, decimals, unit).replaceFirst("<data ", "<data id=\"" + id + "\" ");
    }

    /** A count with its noun: "1 line", "1,204 lines". */
    static String n(long v, String singular, String plural) {
        return "<data value=\"" + v + "\">"
                + String.format(Locale.ROOT, "%,d", v).replace(",", "\u2009") + NBSP + esc(v == 1 ? singular : plural)
                + "</data>";
    }

    static String n(String id, long v, String singular, String plural) {
        return n(v, singular, plural).replaceFirst("<data ", "<data id=\"" + id + "\" ");
    }

    /** A share 0..1 as per cent. */
    static String pct(double share, int decimals) {
        return q(100 * share, decimals, "%");
    }

    /** A wall-clock time, readable, its ISO form in the time element. */
    static String time(Instant t) {
        return t == null
                ? "<span class=\"na\">unknown</span>"
                : "<time datetime=\"" + t.truncatedTo(java.time.temporal.ChronoUnit.SECONDS) + "\">" + TIME.format(t)
                        + "</time>";
    }

    /** Minutes and seconds: "14 min 05 s" (its value in seconds). */
    static String duration(double s) {
        if (!Double.isFinite(s)) {
            return "<span class=\"na\">n/a</span>";
        }
        long t = Math.round(s);
        String text = t >= 3600
                ? String.format(Locale.ROOT, "%d h %02d min %02d s", t / 3600, t / 60 % 60, t % 60)
                : t >= 60 ? String.format(Locale.ROOT, "%d min %02d s", t / 60, t % 60) : t + NBSP + "s";
        return "<data value=\"" + s + "\">" + text.replace(" ", NBSP) + "</data>";
    }

    /** lineSeq ranges, "12-40, 77", at most {@code max} of them and how many more. */
    static String ranges(List<SeqRange> rs, int max) {
        if (rs.isEmpty()) {
            return "none";
        }
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < Math.min(max, rs.size()); i++) {
            if (i > 0) {
                b.append(", ");
            }
            SeqRange r = rs.get(i);
            b.append(r.first() == r.last() ? Long.toString(r.first()) : r.first() + "\u2013" + r.last());
        }
        if (rs.size() > max) {
            b.append(" and ").append(rs.size() - max).append(" more ranges");
        }
        return esc(b.toString());
    }

    /** A PNG as an image element with a data: URI; {@code alt} is its text for readers that cannot see it. */
    static String img(ReportFigures.Png png, String id, String alt) {
        return "<img id=\"" + id + "\" src=\"data:image/png;base64,"
                + Base64.getEncoder().encodeToString(png.data()) + "\" width=\"" + png.width() + "\" height=\""
                + png.height() + "\" alt=\"" + esc(alt) + "\">";
    }

    /** A NavMote or NetMote id as the window shows it: 0x8001. */
    static String hex(int id) {
        return String.format(Locale.ROOT, "0x%04x", id);
    }
}
