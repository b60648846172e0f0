package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.link.record.RecorderHealth;
import org.netconsole.toolkit.LookAndFeel;

/** The recorder's badge: green while every byte is written, red while writes fail, amber for a hole. */
class RecorderBadgeTest {
    @TempDir
    Path dir;

    @Test
    void showsTheStateAndKeepsTheGapInTheTooltip() throws Exception {
        RecorderHealth failing = new RecorderHealth(
                RecorderHealth.State.FAILING,
                dir,
                "cannot write packets.jsonl: No space left on device",
                1,
                61_234,
                1_988,
                2);
        RecorderHealth gaps = new RecorderHealth(
                RecorderHealth.State.GAPS,
                dir,
                "cannot write packets.jsonl: No space left on device",
                1,
                61_234,
                1_988,
                0);
        AtomicReference<String[]> seen = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            RecorderBadge b = new RecorderBadge();
            List<String> out = new java.util.ArrayList<>();
            out.add(String.valueOf(b.isVisible()));
            b.setHealth(new RecorderHealth(RecorderHealth.State.OK, dir, "", 0, 0, 0, 0));
            out.add(b.getText() + "|" + b.getBackground().equals(RecorderBadge.OK));
            b.setHealth(failing);
            out.add(b.getText() + "|" + b.getBackground().equals(RecorderBadge.FAILING) + "|" + b.getToolTipText());
            b.setHealth(gaps);
            out.add(b.getText() + "|" + b.getBackground().equals(RecorderBadge.GAPS) + "|" + b.getToolTipText());
            b.setHealth(null);
            out.add(String.valueOf(b.isVisible()));
            seen.set(out.toArray(String[]::new));
        });
        String[] s = seen.get();
        assertThat(s[0]).isEqualTo("false");
        assertThat(s[1]).isEqualTo("\u25CF REC|true");
        assertThat(s[2]).startsWith("\u25CF REC FAILING|true|REC FAILING (cannot write packets.jsonl: No space left");
        assertThat(s[3]).startsWith("\u25CF REC GAP|true|REC 1 gap: 61,234 bytes and 1,988 packets missed");
        assertThat(s[4]).isEqualTo("false");
    }

    @Test
    void theStatusBarWithAFailingRecordingLooksLikeAnInstrument() throws Exception {
        Path png = Path.of("target", "screenshots", "statusbar-recorder.png");
        Files.createDirectories(png.getParent());
        SwingUtilities.invokeAndWait(() -> {
            LookAndFeel.install(false);
            StatusBar bar = new StatusBar(new EventLog(java.time.Clock.systemUTC()));
            bar.update(
                    ModelSnapshot.EMPTY,
                    new AppController.SourceInfo(
                            "serial@/dev/ttyUSB0",
                            true,
                            null,
                            dir,
                            "cannot write packets.jsonl: No space left on device; received data is being lost"));
            bar.showRecorder(new RecorderHealth(
                    RecorderHealth.State.FAILING,
                    dir,
                    "cannot write packets.jsonl: No space left on device",
                    1,
                    61_234,
                    1_988,
                    2));
            bar.setSize(1400, 28);
            bar.doLayout();
            BufferedImage img = new BufferedImage(1400, 28, BufferedImage.TYPE_INT_RGB);
            bar.printAll(img.getGraphics());
            try {
                ImageIO.write(img, "png", png.toFile());
            } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        });
        assertThat(Files.size(png)).isPositive();
    }

    @Test
    void theControllerExposesTheRecordersHealth() throws Exception {
        try (AppController c = new AppController(dir, s -> {})) {
            assertThat(c.recorderHealth()).isNull();
            AppControllerTest.TestSource src = new AppControllerTest.TestSource();
            c.connect(src);
            assertThat(c.recorderHealth())
                    .as("no recording before the first byte")
                    .isNull();
            src.sink.onBytes(new byte[] {0x7e}, 0, 1, 0);
            assertThat(c.recorderHealth().state()).isEqualTo(RecorderHealth.State.OK);
            assertThat(c.recorderHealth().folder()).isEqualTo(c.sourceInfo().recordingFolder());
        }
    }
}
