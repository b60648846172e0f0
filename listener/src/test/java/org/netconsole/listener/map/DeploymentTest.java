package org.netconsole.listener.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.link.BadInputException;
import org.netconsole.listener.control.PaPower;

class DeploymentTest {
    @TempDir
    Path dir;

    @Test
    void serialIdIsColumnAndRowOnTheGrid() throws Exception {
        Path f = Files.writeString(
                dir.resolve("d.json"),
                "{\"origin\": {\"east\": 5, \"north\": -2.5}, \"spacing\": 12.5, \"netmotes\": [101, 2305]}");
        Deployment d = Deployment.read(f);
        assertThat(d.east(2305)).isEqualTo(5 + 23 * 12.5);
        assertThat(d.north(2305)).isEqualTo(-2.5 + 5 * 12.5);
        assertThat(d.netmotes()).containsExactly(101, 2305);
        assertThat(Deployment.DEFAULT.spacing()).isEqualTo(10.0);
        assertThat(Deployment.DEFAULT.east(304)).isEqualTo(30.0);
        assertThat(Deployment.DEFAULT.north(304)).isEqualTo(40.0);
    }

    @Test
    void badFilesAreOneLine() throws Exception {
        assertThatThrownBy(() -> Deployment.read(dir.resolve("none.json")))
                .isInstanceOf(BadInputException.class)
                .hasMessageContaining("no such file");
        Path bad = Files.writeString(dir.resolve("bad.json"), "{\"spacing\": -1}");
        assertThatThrownBy(() -> Deployment.read(bad))
                .isInstanceOf(BadInputException.class)
                .hasMessageContaining("spacing");
        Path junk = Files.writeString(dir.resolve("junk.json"), "not json");
        assertThatThrownBy(() -> Deployment.read(junk))
                .isInstanceOf(BadInputException.class)
                .hasMessageContaining("not a JSON deployment file");
        Path id = Files.writeString(dir.resolve("id.json"), "{\"netmotes\": [0]}");
        assertThatThrownBy(() -> Deployment.read(id)).hasMessageContaining("1..9999");
    }

    @Test
    void rfPowerAnchorsFromTheProtocol() {
        assertThat(PaPower.forRegister(0x0F).orElseThrow().dBm()).isZero();
        assertThat(PaPower.forRegister(0xFF).orElseThrow().dBm()).isEqualTo(5);
        assertThat(PaPower.forDbm(0).orElseThrow().paPow()).isEqualTo(0x0F);
        // one register per label, ascending power with the register value
        for (int i = 1; i < PaPower.AT_433_MHZ.size(); i++) {
            assertThat(PaPower.AT_433_MHZ.get(i).dBm())
                    .isGreaterThan(PaPower.AT_433_MHZ.get(i - 1).dBm());
            assertThat(PaPower.AT_433_MHZ.get(i).paPow())
                    .isGreaterThan(PaPower.AT_433_MHZ.get(i - 1).paPow());
        }
        assertThat(PaPower.describe(0x40)).isEqualTo("PA_POW 0x40");
        assertThat(PaPower.describe(0x0F)).isEqualTo("+0 dBm");
    }
}
