package org.netconsole.listener.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.JTable;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.compare.Compare;
import org.netconsole.link.compare.CompareReport;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.listener.control.FakeMote;
import org.netconsole.listener.map.Deployment;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.toolkit.EdtWatchdog;
import org.netconsole.toolkit.LookAndFeel;

/** Drives the Listener window under Xvfb and writes a screenshot of each view to target/screenshots/. */
@org.junit.jupiter.api.extension.ExtendWith(EdtWatchdog.class)
class ListenerGuiTest {
    static final Path SHOTS = Path.of("target", "screenshots");

    @TempDir
    Path dir;

    private ListenerFrame frame;

    @AfterEach
    void close() throws Exception {
        if (frame != null) {
            SwingUtilities.invokeAndWait(() -> frame.dispose());
        }
    }

    static void waitFor(BooleanSupplier cond, long timeoutMs, String what) {
        await(what).atMost(Duration.ofMillis(timeoutMs)).until(cond::getAsBoolean);
    }

    /** {@link #onEdt} for a condition: a failure on the EDT fails the wait. */
    static <T> T onEdtUnchecked(java.util.concurrent.Callable<T> c) {
        try {
            return onEdt(c);
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    static <T> T onEdt(java.util.concurrent.Callable<T> c) throws Exception {
        AtomicReference<T> r = new AtomicReference<>();
        AtomicReference<Exception> ex = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                r.set(c.call());
            } catch (Exception e) {
                ex.set(e);
            }
        });
        if (ex.get() != null) {
            throw ex.get();
        }
        return r.get();
    }

    void shot(String name) throws Exception {
        waitFor(() -> onEdtUnchecked(frame::viewsCurrent), 5_000, "the views to show what was collected");
        Files.createDirectories(SHOTS);
        BufferedImage img = onEdt(() -> {
            BufferedImage i = new BufferedImage(frame.getWidth(), frame.getHeight(), BufferedImage.TYPE_INT_RGB);
            frame.getRootPane().paint(i.getGraphics());
            return i;
        });
        ImageIO.write(img, "png", SHOTS.resolve(name + ".png").toFile());
    }

    @Test
    void everyViewWithAFieldRecording() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "needs a display: run under xvfb-run -a");
        SimulationResult sim = FieldTest.run(ScenarioSpec.track(1), 4, LossProfile.HARSH, Dialect.TINYOS1);
        Path l = Files.write(dir.resolve("listener.uart"), sim.listenerCapture());
        Path r = Files.write(dir.resolve("capture.uart"), sim.relayCapture());
        long expected = PacketInput.read(l, p -> {}).packets();
        GroundTruth.NetworkTruth net = sim.truth().network();
        Deployment dep = new Deployment(
                0,
                0,
                net.gridSpacingM(),
                net.netmotes().stream().map(GroundTruth.NodeTruth::id).toList(),
                null);
        int someNetMote = net.netmotes().get(net.netmotes().size() / 2).id();
        org.netconsole.maps.GeoMap stadium = new org.netconsole.maps.MapLibrary(null).load("stadium");
        frame = EdtWatchdog.exempt("building the window", () -> {
            LookAndFeel.install(false);
            ListenerFrame f = new ListenerFrame(dep, stadium, dir.resolve("rec"));
            f.setSize(1280, 800);
            f.setVisible(true);
            return f;
        });
        SwingUtilities.invokeAndWait(() -> frame.connect("file:" + l));
        waitFor(() -> frame.tracker().packets() == expected, 20_000, "the replay");
        shot("listener-packets");

        onEdt(() -> {
            frame.tabs().setSelectedIndex(1);
            return null;
        });
        shot("listener-sessions");
        JTable sessions = onEdt(() -> findTable(frame.tabs().getSelectedComponent()));
        assertThat(onEdt(sessions::getRowCount)).isEqualTo(1);
        assertThat(onEdt(() -> sessions.getValueAt(0, 0))).isEqualTo("0x8001");

        // click a NetMote on the map: the controls follow
        onEdt(() -> {
            frame.tabs().setSelectedIndex(2);
            return null;
        });
        NetMoteMap map = onEdt(() -> find(frame.tabs().getSelectedComponent(), NetMoteMap.class));
        waitFor(
                () -> onEdtUnchecked(() -> frame.viewsCurrent() && map.isShowing() && map.getWidth() > 0),
                5_000,
                "the NetMote map laid out with the nodes");
        Point p = locate(map, someNetMote);
        onEdt(() -> {
            map.dispatchEvent(new MouseEvent(
                    map,
                    MouseEvent.MOUSE_PRESSED,
                    System.currentTimeMillis(),
                    0,
                    p.x,
                    p.y,
                    1,
                    false,
                    MouseEvent.BUTTON1));
            return null;
        });
        assertThat(onEdt(map::selected)).isEqualTo(someNetMote);
        shot("listener-netmotes");

        onEdt(() -> {
            frame.tabs().setSelectedIndex(3);
            frame.comparePanel().compare(l, r);
            return null;
        });
        CompareReport expect = Compare.standard().run(l, r);
        JTable compared = onEdt(() -> findTable(frame.comparePanel()));
        waitFor(() -> onEdtUnchecked(compared::getRowCount) == 1, 20_000, "the compare");
        assertThat(onEdt(() -> compared.getValueAt(0, 4)))
                .isEqualTo(expect.sessions().get(0).missingCount());
        assertThat(expect.sessions().get(0).missingCount()).isPositive();
        shot("listener-compare");
    }

    @Test
    void controlsOverASerialLinkWithConfirmationForBroadcasts() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "needs a display: run under xvfb-run -a");
        try (FakeMote mote = new FakeMote(dir)) {
            mote.answer = c -> c.target() == 0xFFFF
                    ? List.of(
                            new Message.ControlAck(101, c.seq(), c.command(), 0),
                            new Message.ControlAck(102, c.seq(), c.command(), 0))
                    : List.of(new Message.ControlAck(c.target(), c.seq(), c.command(), 0));
            Deployment dep = new Deployment(0, 0, 10, List.of(101, 102, 201, 202), null);
            frame = EdtWatchdog.exempt("building the window", () -> {
                LookAndFeel.install(false);
                ListenerFrame f = new ListenerFrame(dep, null, dir.resolve("rec"));
                f.setSize(1280, 800);
                f.setVisible(true);
                return f;
            });
            SwingUtilities.invokeAndWait(() -> {
                frame.connect(mote.source());
                frame.tabs().setSelectedIndex(2);
            });
            waitFor(() -> frame.link() != null, 10_000, "the serial link");
            onEdt(() -> {
                frame.selectNetMote(102);
                return null;
            });
            ControlPanel cp = frame.controlPanel();
            javax.swing.JButton restart = onEdt(() -> button(cp, "Restart"));
            onEdt(() -> {
                restart.doClick(0);
                return null;
            });
            javax.swing.JTextArea log = onEdt(() -> find(cp, javax.swing.JTextArea.class));
            waitFor(() -> log.getText().contains("CONTROL_ACK from 102: ok"), 10_000, "the CONTROL_ACK");
            assertThat(mote.received.get(0).target()).isEqualTo(102);

            // a broadcast asks first; cancel sends nothing, OK sends it
            javax.swing.JCheckBox all = onEdt(() -> find(cp, javax.swing.JCheckBox.class));
            onEdt(() -> {
                all.setSelected(true);
                return null;
            });
            SwingUtilities.invokeLater(() -> restart.doClick(0));
            answerDialog("Cancel");
            waitFor(() -> log.getText().contains("Cancelled"), 5_000, "the cancel");
            assertThat(mote.received).hasSize(1);
            SwingUtilities.invokeLater(() -> restart.doClick(0));
            shotOfDialog("listener-broadcast-confirm");
            answerDialog("OK");
            waitFor(() -> log.getText().contains("CONTROL_ACK from 101: ok"), 10_000, "the broadcast acks");
            assertThat(mote.received.get(1).target()).isEqualTo(0xFFFF);
            shot("listener-controls");
            assertThat(Files.list(dir.resolve("rec")).count())
                    .as("live links are recorded")
                    .isEqualTo(1);
        }
    }

    static javax.swing.JButton button(java.awt.Container c, String text) {
        for (java.awt.Component k : c.getComponents()) {
            if (k instanceof javax.swing.JButton b && text.equals(b.getText())) {
                return b;
            }
            if (k instanceof java.awt.Container cc) {
                javax.swing.JButton b = button(cc, text);
                if (b != null) {
                    return b;
                }
            }
        }
        return null;
    }

    static javax.swing.JDialog dialog() {
        for (java.awt.Window w : java.awt.Window.getWindows()) {
            if (w instanceof javax.swing.JDialog d && d.isShowing()) {
                return d;
            }
        }
        return null;
    }

    void shotOfDialog(String name) throws Exception {
        waitFor(
                () -> onEdtUnchecked(() -> dialog() != null && dialog().isValid()),
                5_000,
                "the confirmation dialog laid out");
        javax.swing.JDialog d = onEdt(ListenerGuiTest::dialog);
        BufferedImage img = onEdt(() -> {
            BufferedImage i = new BufferedImage(d.getWidth(), d.getHeight(), BufferedImage.TYPE_INT_RGB);
            d.getRootPane().paint(i.getGraphics());
            return i;
        });
        Files.createDirectories(SHOTS);
        ImageIO.write(img, "png", SHOTS.resolve(name + ".png").toFile());
    }

    static void answerDialog(String text) throws Exception {
        waitFor(() -> dialog() != null, 5_000, "the confirmation dialog");
        javax.swing.JDialog d = dialog();
        onEdt(() -> {
            button(d.getContentPane(), text).doClick(0);
            return null;
        });
        waitFor(() -> dialog() == null, 5_000, "the dialog to close");
    }

    /** Where NetMote {@code id} is drawn, checked against what its tooltip names there. */
    static Point locate(NetMoteMap map, int id) {
        Point p = map.screen(id);
        String tip = map.getToolTipText(new MouseEvent(map, MouseEvent.MOUSE_MOVED, 0, 0, p.x, p.y, 0, false));
        assertThat(tip).as("NetMote " + id + " on the map").contains("NetMote " + id + "</b>");
        return p;
    }

    static JTable findTable(java.awt.Component c) {
        return find(c, JTable.class);
    }

    static <T> T find(java.awt.Component c, Class<T> type) {
        if (type.isInstance(c)) {
            return type.cast(c);
        }
        if (c instanceof java.awt.Container k) {
            for (java.awt.Component child : k.getComponents()) {
                T t = find(child, type);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }
}
