package org.netconsole.link.compare;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.netconsole.core.msg.Message;
import org.netconsole.link.BadInputException;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.link.heard.DumpTracker;

/**
 * Reads a listener recording and a RelayMote recording (each a raw capture or a JSON Lines dump)
 * and compares them. Runs on the caller's thread. Bad input is a {@link BadInputException} with one line.
 */
public final class Compare {
    private final java.util.function.Supplier<RelayUnwrapper> unwrappers;

    public Compare(java.util.function.Supplier<RelayUnwrapper> unwrappers) {
        this.unwrappers = unwrappers;
    }

    /** With the shared dr-core reassembly. */
    public static Compare standard() {
        return new Compare(ReassemblyUnwrapper::new);
    }

    public CompareReport run(Path listenerInput, Path relayInput) throws IOException {
        RelayUnwrapper unwrapper = unwrappers.get();
        DumpTracker tracker = new DumpTracker();
        long[] used = {0, 0};
        long[] exfilOnListener = {0};
        PacketInput.Summary ls = read(listenerInput, p -> {
            if (p.message() instanceof Message.NavDump || p.message() instanceof Message.NavDumpAck) {
                used[0]++;
            } else if (p.message() instanceof Message.Exfil) {
                exfilOnListener[0]++;
            }
            tracker.accept(p);
        });
        if (used[0] == 0) {
            throw new BadInputException(listenerInput + ": no NAV_DUMP or NAV_DUMP_ACK packets"
                    + (exfilOnListener[0] > 0
                            ? " but " + exfilOnListener[0]
                                    + " EXFIL: is this the RelayMote recording? (the listener recording comes first)"
                            : " (" + ls.packets() + " packets): not a listener recording"));
        }
        long[] dumpOnRelay = {0};
        PacketInput.Summary rs = read(relayInput, p -> {
            if (p.message() instanceof Message.Exfil e) {
                unwrapper.add(e, p.offset());
            } else if (p.message() instanceof Message.NavDump) {
                dumpOnRelay[0]++;
            }
        });
        if (unwrapper.copies() == 0) {
            // nothing to compare with: calling every line missing would blame the network for a wrong file
            throw new BadInputException(relayInput + ": no EXFIL among its " + rs.packets() + " packets"
                    + (dumpOnRelay[0] > 0
                            ? " but " + dumpOnRelay[0]
                                    + " NAV_DUMP: is this the listener recording? (the RelayMote recording comes second)"
                            : ": not a RelayMote recording of NavMote data"));
        }
        List<SessionComparison> sessions = DumpComparison.compare(tracker.sessions(), unwrapper.finish());
        return new CompareReport(
                summary(listenerInput, ls, used[0]), summary(relayInput, rs, unwrapper.copies()), sessions);
    }

    private static PacketInput.Summary read(
            Path path, java.util.function.Consumer<org.netconsole.core.msg.ReceivedPacket> out) throws IOException {
        try {
            PacketInput.Summary s = PacketInput.read(path, out);
            if (s.packets() == 0) {
                throw new BadInputException(PacketInput.notOurs(path, s));
            }
            return s;
        } catch (PacketInput.InputException e) {
            throw new BadInputException(e.getMessage());
        } catch (java.nio.file.AccessDeniedException e) {
            throw new BadInputException(path + ": permission denied");
        }
    }

    private static CompareReport.InputSummary summary(Path p, PacketInput.Summary s, long used) {
        return new CompareReport.InputSummary(
                p.toString(),
                s.format() == PacketInput.Format.JSONL ? "jsonl" : "capture",
                s.packets(),
                used,
                s.badLines(),
                s.gaps());
    }
}
