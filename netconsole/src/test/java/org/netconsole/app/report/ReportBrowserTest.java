package org.netconsole.app.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.cli.ReportFixture;

/**
 * The report in a real browser: headless Chromium (Debian's {@code chromium}) renders it to a screenshot and
 * prints it to PDF on A4. Runs only where Chromium is installed ({@code apt-get install chromium}); the
 * parser-based tests cover the structure everywhere. The pictures are left in
 * {@code netconsole/target/report-browser/} to look at.
 */
class ReportBrowserTest {
    private static final Path CHROMIUM = Path.of("/usr/bin/chromium");

    @TempDir
    Path dir;

    private void chromium(Path profile, String... args) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(
                CHROMIUM.toString(),
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--hide-scrollbars",
                "--user-data-dir=" + profile));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd)
                .redirectErrorStream(true)
                .redirectOutput(dir.resolve("chromium.log").toFile())
                .start();
        // a guard against a browser that never exits, not a measurement
        if (!p.waitFor(180, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new AssertionError("chromium did not finish: " + String.join(" ", cmd));
        }
        assertThat(p.exitValue())
                .as(Files.readString(dir.resolve("chromium.log")))
                .isZero();
    }

    @Test
    void chromiumRendersTheReportAndPrintsItOnA4() throws Exception {
        assumeTrue(Files.isExecutable(CHROMIUM), "Chromium is not installed");
        Path report = ReportFixture.reports(dir)[0];
        Path out = Path.of("target/report-browser");
        Files.createDirectories(out);
        Path png = out.resolve("report.png");
        Path pdf = out.resolve("report.pdf");
        Files.deleteIfExists(png);
        Files.deleteIfExists(pdf);
        chromium(
                dir.resolve("profile1"),
                "--window-size=1280,4000",
                "--screenshot=" + png.toAbsolutePath(),
                report.toUri().toString());
        BufferedImage shot = ImageIO.read(png.toFile());
        assertThat(shot.getWidth()).isEqualTo(1280);
        // the page is drawn with its figures: the map's track red and the walk's blue are on screen
        int blue = 0;
        int red = 0;
        for (int y = 0; y < shot.getHeight(); y += 2) {
            for (int x = 0; x < shot.getWidth(); x += 2) {
                int rgb = shot.getRGB(x, y) & 0xFFFFFF;
                int r = rgb >> 16;
                int g = rgb >> 8 & 0xFF;
                int b = rgb & 0xFF;
                blue += b > 140 && r < 80 && g < 130 ? 1 : 0;
                red += r > 170 && g < 110 && b < 90 ? 1 : 0;
            }
        }
        assertThat(blue).as("walk-blue pixels").isGreaterThan(2000);
        assertThat(red).as("track-red pixels").isGreaterThan(2000);

        chromium(
                dir.resolve("profile2"),
                "--no-pdf-header-footer",
                "--print-to-pdf=" + pdf.toAbsolutePath(),
                report.toUri().toString());
        String text = new String(Files.readAllBytes(pdf), StandardCharsets.ISO_8859_1);
        assertThat(text).startsWith("%PDF-");
        Matcher pages = Pattern.compile("/Type\\s*/Page[^s]").matcher(text);
        int n = 0;
        while (pages.find()) {
            n++;
        }
        assertThat(n).as("A4 pages").isBetween(4, 14);
        // A4 is 595 x 842 points
        assertThat(text).containsPattern("/MediaBox\\s*\\[\\s*0 0 59[45](\\.\\d+)? 84[12](\\.\\d+)?\\s*\\]");
    }
}
