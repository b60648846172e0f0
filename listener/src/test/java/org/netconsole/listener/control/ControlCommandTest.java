package org.netconsole.listener.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static org.netconsole.listener.ListenerCli.cli;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.msg.Message;
import org.netconsole.listener.ListenerCli.Run;

/** `listener control ...` over a socat pty pair with a fake base station and motes on the other end. */
class ControlCommandTest {
    @TempDir
    Path dir;

    FakeMote mote;

    @BeforeEach
    void start() throws Exception {
        assumeTrue(new java.io.File("/usr/bin/socat").canExecute(), "needs socat (apt-get install -y socat)");
        mote = new FakeMote(dir);
    }

    @AfterEach
    void stop() throws Exception {
        if (mote != null) {
            mote.close();
        }
    }

    @Test
    void restartOneNetMote() {
        Run r = cli("control", "restart", "--node", "101", "--source", mote.source());
        assertThat(r.exit()).as(r.out() + r.err()).isZero();
        assertThat(r.out())
                .contains("RESTART to 101")
                .contains("CONTROL_ACK from 101: ok")
                .contains("done");
        assertThat(mote.received).hasSize(1);
        Message.Control c = mote.received.get(0);
        assertThat(c.target()).isEqualTo(101);
        assertThat(c.command()).isEqualTo(Message.Control.RESTART);
    }

    @Test
    void linkAckLostOnceIsRetried() {
        mote.linkAcksToDrop = 1;
        Run r = cli("control", "telemetry-interval", "--node", "203", "--seconds", "30", "--source", mote.source());
        assertThat(r.exit()).as(r.out() + r.err()).isZero();
        assertThat(r.out()).contains("after 2 frames");
        assertThat(mote.received.get(0).arg()).isEqualTo(30);
        assertThat(mote.received.get(0).command()).isEqualTo(Message.Control.TELEMETRY_INTERVAL);
    }

    @Test
    void broadcastNeedsYesAndCollectsEveryAck() {
        Run refused = cli("control", "rf-power", "--node", "all", "--dbm", "0", "--source", mote.source());
        assertThat(refused.exit()).isEqualTo(2);
        assertThat(refused.err()).contains("--yes");
        assertThat(mote.received).isEmpty();

        mote.answer = c -> List.of(
                new Message.ControlAck(101, c.seq(), c.command(), 0),
                new Message.ControlAck(102, c.seq(), c.command(), 0),
                new Message.ControlAck(203, c.seq(), c.command(), 0));
        Run r = cli(
                "control",
                "rf-power",
                "--node",
                "all",
                "--dbm",
                "0",
                "--yes",
                "--ack-wait",
                "500",
                "--source",
                mote.source());
        assertThat(r.exit()).as(r.out() + r.err()).isZero();
        assertThat(r.out())
                .contains("CONTROL_ACK from 101: ok")
                .contains("CONTROL_ACK from 102: ok")
                .contains("CONTROL_ACK from 203: ok");
        Message.Control c = mote.received.get(0);
        assertThat(c.target()).isEqualTo(0xFFFF);
        assertThat(c.arg()).isEqualTo(0x0F); // 0 dBm per PROTOCOL.md
    }

    @Test
    void refusalAndSilenceAreFailures() {
        mote.answer =
                c -> List.of(new Message.ControlAck(c.target(), c.seq(), c.command(), Message.ControlAck.BAD_ARGUMENT));
        Run bad = cli("control", "rf-power", "--node", "101", "--pa", "0x40", "--source", mote.source());
        assertThat(bad.exit()).isEqualTo(1);
        assertThat(bad.out()).contains("bad argument").contains("FAILED");

        mote.answer = c -> List.of();
        Run silent = cli(
                "control",
                "restart",
                "--node",
                "305",
                "--ack-wait",
                "300",
                "--resends",
                "1",
                "--source",
                mote.source());
        assertThat(silent.exit()).isEqualTo(1);
        assertThat(silent.out()).contains("no CONTROL_ACK from 305 after 2 sends");
        assertThat(mote.received.stream().filter(c -> c.target() == 305)).hasSize(2);
        // both sends carry the same seq, so a mote can tell a repeat
        assertThat(mote.received.stream()
                        .filter(c -> c.target() == 305)
                        .map(Message.Control::seq)
                        .distinct())
                .hasSize(1);
    }

    @Test
    void navResetCarriesTheStartPosition() {
        mote.answer = c -> List.of(new Message.ControlAck(0x8001, c.seq(), c.command(), 0));
        Run r = cli("control", "nav-reset", "--navmote", "0x8001", "--start", "12.5,-3", "--source", mote.source());
        assertThat(r.exit()).as(r.out() + r.err()).isZero();
        Message.Control c = mote.received.get(0);
        assertThat(c.target()).isEqualTo(0x8001);
        assertThat(c.xDm()).isEqualTo(125);
        assertThat(c.yDm()).isEqualTo(-30);
    }

    @Test
    void badArgumentsAreOneLine() {
        for (String[] args : List.of(
                new String[] {"control", "restart", "--node", "abc", "--source", mote.source()},
                new String[] {"control", "restart", "--node", "12000", "--source", mote.source()},
                new String[] {"control", "rf-power", "--node", "101", "--dbm", "3", "--source", mote.source()},
                new String[] {"control", "rf-power", "--node", "101", "--source", mote.source()},
                new String[] {"control", "nav-reset", "--navmote", "101", "--start", "0,0", "--source", mote.source()},
                new String[] {"control", "nav-reset", "--navmote", "0x8001", "--start", "x", "--source", mote.source()},
                new String[] {
                    "control", "telemetry-interval", "--node", "101", "--seconds", "0", "--source", mote.source()
                },
                new String[] {
                    "control", "restart", "--node", "101", "--source", "serial@" + dir.resolve("nope") + ":57600"
                },
                new String[] {"control", "restart", "--node", "101", "--source", "bogus@x"},
                new String[] {"control", "restart", "--node", "101"})) {
            Run r = cli(args);
            // a port that cannot be opened is 1, as in the gateway (README "Exit status"); bad input 2
            boolean noPort = String.join(" ", args).contains("serial@" + dir.resolve("nope"));
            assertThat(r.exit()).as(String.join(" ", args) + "\n" + r.err()).isEqualTo(noPort ? 1 : 2);
            assertThat(r.err()).doesNotContain("Exception").doesNotContain("\tat ");
            assertThat(r.err().lines().count()).as(r.err()).isBetween(1L, 2L);
        }
        assertThat(mote.received).isEmpty();
    }
}
