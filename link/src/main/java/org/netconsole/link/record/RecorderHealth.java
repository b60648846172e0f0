package org.netconsole.link.record;

import java.nio.file.Path;
import java.util.Locale;

/**
 * How a {@link SessionRecorder} is doing, for a status line, a GUI badge and an exit status; immutable.
 * A recording that failed once stays {@link State#GAPS} after it resumed: the hole is permanent.
 *
 * @param state         OK, FAILING (writes fail now, data is being lost) or GAPS (resumed, with holes)
 * @param folder        the recording folder
 * @param error         the last write error ("" when none)
 * @param gaps          outages so far (an open one included): times writing failed after working
 * @param bytesMissed   RelayMote bytes received but not in capture.uart
 * @param packetsMissed packets received but not in packets.jsonl
 * @param notesPending  holes whose mark could not be written into the recording yet
 */
public record RecorderHealth(
        State state, Path folder, String error, long gaps, long bytesMissed, long packetsMissed, int notesPending) {

    public enum State {
        OK,
        FAILING,
        GAPS
    }

    public boolean ok() {
        return state == State.OK;
    }

    /** A short phrase for a status line: "REC ok", "REC FAILING: ...", "REC 1 gap: ...". */
    public String line() {
        return switch (state) {
            case OK -> "REC ok";
            case FAILING ->
                String.format(
                        Locale.ROOT,
                        "REC FAILING (%s): losing data, %,d bytes and %,d packets" + " missed so far, retrying",
                        error,
                        bytesMissed,
                        packetsMissed);
            case GAPS ->
                String.format(
                        Locale.ROOT,
                        "REC %d gap%s: %,d bytes and %,d packets missed (%s)%s",
                        gaps,
                        gaps == 1 ? "" : "s",
                        bytesMissed,
                        packetsMissed,
                        error,
                        notesPending > 0 ? "; " + notesPending + " hole(s) not yet marked in the files" : "");
        };
    }

    /** The log line for a change to this state: loud when writing starts failing and when it resumes. */
    public String changeLine() {
        return switch (state) {
            case FAILING ->
                "error: recording in " + folder + " FAILING: " + error
                        + "; received data is being lost, retrying with every write";
            case GAPS ->
                "recording resumed in " + folder + "; " + line()
                        + "; the hole is marked in packets.jsonl and capture.uart.gaps";
            case OK -> "recording ok in " + folder;
        };
    }
}
