package org.netconsole.app.cli;

import java.util.List;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.SessionId;
import picocli.CommandLine.Option;

/** {@code --session 8001-1}: which (navmote, session) a calibration command uses when the input holds several. */
public final class SessionOption {
    @Option(
            names = "--session",
            paramLabel = "NAVMOTE-SESSION",
            converter = SessionId.Converter.class,
            description =
                    "the session to use, as in process's file names (e.g. 8001-1); needed when the input has several")
    SessionId session;

    public SessionLines pick(List<SessionLines> sessions) {
        return pick(session, sessions);
    }

    /** The session {@code which} names, or the only one when null. */
    static SessionLines pick(SessionId which, List<SessionLines> sessions) {
        if (which != null) {
            return sessions.stream()
                    .filter(s -> which.matches(s.key()))
                    .findFirst()
                    .orElseThrow(() -> new Cli.UserException(
                            "--session: no session " + which + " in the input (it has " + labels(sessions) + ")"));
        }
        if (sessions.size() > 1) {
            throw new Cli.UserException("the input has " + sessions.size() + " sessions (" + labels(sessions)
                    + "): choose one with --session");
        }
        return sessions.get(0);
    }

    private static String labels(List<SessionLines> s) {
        return String.join(", ", s.stream().map(x -> x.key().label()).toList());
    }
}
