package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;
import java.time.Instant;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.List;
import org.netconsole.core.text.AsciiBytes;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * The trajectory CSV, the one of the GUI's export and of {@code process}: one row per position, point 0 the
 * start, point i where step i ended ({@link #COLUMNS}, plus {@code lat_deg,lon_deg} when the map has a
 * geodetic anchor: QGIS "delimited text" takes them as X = lon_deg, Y = lat_deg; GpsPrune maps the columns
 * on import). Dot decimals, nothing quoted (no value can hold a comma, a quote or a line break); the start's
 * {@code heading_deg} is empty (no step). Columns: docs/MAPS.md, "Trajectory files". Written row by row into
 * one buffer rather than through jackson-dataformat-csv: its per-value calls made a 24-hour session's CSV
 * (175,000 rows) about 3x slower to write.
 */
public final class CsvWriter {
    /** The columns, in order, without the geodetic pair. */
    public static final List<String> COLUMNS = List.of(
            "point",
            "t_s",
            "time_utc",
            "east_m",
            "north_m",
            "heading_deg",
            "length_m",
            "interpolated",
            "disturbed",
            "bridged");

    private static final DateTimeFormatter MINUTE =
            DateTimeFormatter.ofPattern("uuuu-MM-dd'T'HH:mm:").withZone(ZoneOffset.UTC);

    private CsvWriter() {}

    public static void write(ExportTrack track, OutputStream out) throws IOException {
        write(track, out, SecondHalf.SPLIT_ROWS);
    }

    /** {@link #write(ExportTrack, OutputStream)} split in halves from {@code splitRows} points on (tests: any). */
    static void write(ExportTrack track, OutputStream out, int splitRows) throws IOException {
        LocalTangentPlane plane = track.anchor();
        // every character is ASCII (numbers, flags, the column names), so the rows are built as their UTF-8 bytes
        // and handed to the stream in blocks: no String per row and no character encoder
        AsciiBytes sb = new AsciiBytes(FLUSH_BYTES + 256);
        sb.append(String.join(",", COLUMNS)).append(plane == null ? "\n" : ",lat_deg,lon_deg\n");
        int n = track.size();
        if (!SecondHalf.splits(n, splitRows)) {
            rows(track, 0, n, sb, out);
        } else {
            // a day's CSV is one of process's last and longest files: its second half is built on a thread of its
            // own while this one writes the first
            int half = n / 2;
            SecondHalf second = SecondHalf.start(
                    "csv-rows",
                    new SecondHalf.Rows() {
                        @Override
                        public void write(int from, int to, OutputStream o) throws IOException {
                            rows(track, from, to, new AsciiBytes(FLUSH_BYTES + 256), o);
                        }
                    },
                    half,
                    n);
            rows(track, 0, half, sb, out); // on a failure the other thread ends on its own: its rows are dropped
            second.writeTo(out);
        }
        out.flush();
    }

    /** Rows {@code from} to {@code to} (exclusive) after what {@code sb} holds, all of it written to {@code out}. */
    private static void rows(ExportTrack track, int from, int to, AsciiBytes sb, OutputStream out) throws IOException {
        LocalTangentPlane plane = track.anchor();
        UtcMillis utc = new UtcMillis(track.start());
        // a row is a method of its own, called once a row: compiled after a few hundred rows instead of
        // interpreted until this loop's OSR compile after ~60,000 (a day's CSV has 130,000 rows)
        for (int i = from; i < to; i++) {
            row(track, plane, utc, sb, out, i);
        }
        flush(sb, out);
    }

    /** Row i after what {@code sb} holds (flushed to {@code out} first when full). */
    private static void row(
            ExportTrack track, LocalTangentPlane plane, UtcMillis utc, AsciiBytes sb, OutputStream out, int i)
            throws IOException {
        if (sb.size() >= FLUSH_BYTES) {
            flush(sb, out);
        }
        double t = track.timeS(i);
        sb.append(i).append(',');
        Decimals.fixed(sb, t, 3).append(',');
        utc.append(sb, t).append(',');
        Decimals.fixed(sb, track.east(i), 3).append(',');
        Decimals.fixed(sb, track.north(i), 3).append(',');
        if (i > 0) { // the start has no step: no heading
            Decimals.fixed(sb, track.headingDeg(i), 2);
        }
        sb.append(',');
        Decimals.fixed(sb, track.lengthM(i), 3).append(',');
        sb.append(track.interpolated(i))
                .append(',')
                .append(track.disturbed(i))
                .append(',')
                .append(track.bridged(i));
        if (plane != null) {
            GeodeticPoint geo = plane.toGeodetic(track.east(i), track.north(i));
            sb.append(',');
            Decimals.fixed(sb, geo.latDeg(), 8).append(',');
            Decimals.fixed(sb, geo.lonDeg(), 8);
        }
        sb.append('\n');
    }

    private static final int FLUSH_BYTES = 1 << 16;

    private static void flush(AsciiBytes sb, OutputStream out) throws IOException {
        sb.writeTo(out); // and empties it
    }

    /**
     * ISO 8601 UTC with milliseconds ("2026-12-13T10:42:37.500Z"); the minute's text is formatted once (a day's
     * walk crosses 86,400 seconds, and the formatter costs more than the rest of a row).
     */
    private static final class UtcMillis {
        private final long startMs;
        private long minute = Long.MIN_VALUE;
        private String minuteText; // "2026-12-13T10:42:"

        UtcMillis(Instant start) {
            this.startMs = start.toEpochMilli();
        }

        AsciiBytes append(AsciiBytes sb, double timeS) {
            long ms = startMs + Math.round(timeS * 1000);
            long s = Math.floorDiv(ms, 1000);
            long m = Math.floorDiv(s, 60);
            if (m != minute) {
                minute = m;
                minuteText = MINUTE.format(Instant.ofEpochSecond(60 * m));
            }
            int second = (int) Math.floorMod(s, 60);
            int milli = (int) Math.floorMod(ms, 1000);
            sb.append(minuteText)
                    .append(second < 10 ? "0" : "")
                    .append((long) second)
                    .append('.');
            if (milli < 100) {
                sb.append(milli < 10 ? "00" : "0");
            }
            return sb.append((long) milli).append('Z');
        }
    }
}
