package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Path;
import javax.swing.AbstractButton;
import javax.swing.JLabel;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.toolkit.EdtWatchdog;

/**
 * Connect runs off the EDT: a refused connection returns the controls to Connect and says why; a
 * SerialForwarder that accepts but never sends its handshake (a connect that would take 5 s) shows
 * Cancel meanwhile, and Cancel gives Connect back at once. The watchdog fails the test if the EDT
 * waits for the link.
 */
@ExtendWith(EdtWatchdog.class)
class ConnectGuiTest {
    @TempDir
    Path dir;

    MainWindow w;
    FrameFixture f;

    @BeforeEach
    void display() {
        GuiTestSupport.assumeDisplay();
    }

    @AfterEach
    void close() throws Exception {
        if (f != null) {
            f.cleanUp();
        }
    }

    private String text(String name) throws Exception {
        return onEdt(() -> textNow(name));
    }

    /** On the EDT. */
    private String textNow(String name) {
        java.awt.Component c = MainWindowGuiTest.find(w, name);
        return c instanceof AbstractButton b ? b.getText() : ((JLabel) c).getText();
    }

    @Test
    void aRefusedConnectionReturnsTheControlsToConnectAndShowsTheError() throws Exception {
        int closedPort;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            closedPort = s.getLocalPort();
        }
        w = GuiTestSupport.open(dir.resolve("rec"), "refused", false);
        f = new FrameFixture(w);
        f.comboBox("source").replaceText("sf@127.0.0.1:" + closedPort);
        f.button("connect").click();
        await("the error", () -> textNow("status.message").startsWith("cannot connect:"), 10);
        assertThat(text("status.message")).contains("connection refused");
        assertThat(text("connect")).isEqualTo("Connect");
        f.toggleButton("share").requireDisabled();
        assertThat(w.controller().sourceInfo().live()).isFalse();
        assertThat(text("link")).doesNotContain("live");
    }

    @Test
    void aConnectThatHangsShowsCancelAndCancelGivesConnectBackAtOnce() throws Exception {
        try (ServerSocket silent = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            // accepts and never sends the SerialForwarder handshake: the connect waits for it up to 5 s
            Thread acceptor = new Thread(() -> {
                try (Socket s = silent.accept()) {
                    s.getInputStream().read();
                } catch (java.io.IOException e) {
                    // closed by the test
                }
            });
            acceptor.setDaemon(true);
            acceptor.start();
            w = GuiTestSupport.open(dir.resolve("rec"), "hangs", false);
            f = new FrameFixture(w);
            f.comboBox("source").replaceText("sf@127.0.0.1:" + silent.getLocalPort());
            f.button("connect").click();
            assertThat(text("connect")).isEqualTo("Cancel"); // the click returned: the EDT is not in the connect
            assertThat(text("status.message")).startsWith("connecting to sf@127.0.0.1:");
            await("the task strip", () -> w.tasks().isShowing(), 5);
            f.label("task.title").requireText("Connecting to sf@127.0.0.1:" + silent.getLocalPort());
            f.button("connect").click(); // Cancel
            assertThat(text("connect")).isEqualTo("Connect");
            assertThat(text("status.message")).endsWith("cancelled");
            // the attempt ends by itself (handshake timeout) and leaves nothing live
            await(
                    "the attempt ended",
                    () -> !w.controller().sourceInfo().live() && !w.tasks().isShowing(),
                    15);
            assertThat(text("connect")).isEqualTo("Connect");
        }
    }
}
