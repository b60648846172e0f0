package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.io.FileOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.swing.JLabel;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.model.TestFrames;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.link.source.SocatPty;
import org.netconsole.toolkit.EdtWatchdog;

/** A socat pty pair as the RelayMote's cable: connect from the toolbar, unplug, see the reconnect. */
@org.junit.jupiter.api.extension.ExtendWith(EdtWatchdog.class)
class SerialReconnectGuiTest {
    @TempDir
    Path dir;

    private static void send(Path tty, int from, int to) throws IOException {
        try (FileOutputStream out = new FileOutputStream(tty.toFile())) {
            for (int id = from; id < to; id++) {
                out.write(TestFrames.frame(TestFrames.telemetry(id, 0, 1, 1, 0, List.of())));
            }
        }
    }

    @Test
    void unpluggingTheCableShowsReconnectingAndDataFlowsAgainAfterReplug() throws Exception {
        GuiTestSupport.assumeDisplay();
        assumeTrue(SocatPty.available(), "socat is not installed (apt-get install socat)");
        Path recordings = dir.resolve("rec");
        try (SocatPty pty = new SocatPty(dir)) {
            MainWindow w = GuiTestSupport.open(recordings, "serial", false);
            FrameFixture f = new FrameFixture(w);
            try {
                f.comboBox("source").replaceText("serial@" + pty.a() + ":57600");
                f.button("connect").click();
                JLabel link = onEdt(() -> (JLabel) MainWindowGuiTest.find(w, "link"));
                await("connected", () -> link.getText().contains("live"), 10);
                send(pty.b(), 101, 104);
                await("3 nodes", () -> w.snapshot().network().nodes().size() == 4, 10); // + the RelayMote
                pty.unplug();
                await("reconnecting shown", () -> link.getText().contains("reconnecting"), 10);
                pty.replug();
                await("reconnected", () -> link.getText().contains("live"), 15);
                send(pty.b(), 201, 203);
                await("new nodes after the replug", () -> w.snapshot().network().node(202) != null, 10);
                assertThat(onEdt(() -> f.button("connect").target().getText())).isEqualTo("Disconnect");
                f.button("connect").click();
                Path folder = w.controller().sourceInfo().recordingFolder();
                // every byte received, before and after the unplug, is in the recording
                long frames = Files.readAllLines(folder.resolve(SessionRecorder.DUMP_FILE))
                        .size();
                assertThat(frames).isEqualTo(5);
                assertThat(Files.size(folder.resolve(SessionRecorder.CAPTURE_FILE)))
                        .isEqualTo(5L * TestFrames.frame(TestFrames.telemetry(101, 0, 1, 1, 0, List.of())).length);
            } finally {
                f.cleanUp();
            }
        }
    }
}
