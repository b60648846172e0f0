package org.netconsole.link.source;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

class SourceSpecTest {

    @Test
    void serialAsTinyOsWritesIt() {
        assertThat(SourceSpec.parse("serial@/dev/ttyUSB0:57600"))
                .isEqualTo(new SourceSpec.Serial("/dev/ttyUSB0", 57600));
        assertThat(SourceSpec.parse("serial@COM3:19200")).isEqualTo(new SourceSpec.Serial("COM3", 19200));
        assertThat(SourceSpec.parse("serial@/dev/ttyUSB1")).isEqualTo(new SourceSpec.Serial("/dev/ttyUSB1", 57600));
        assertThat(SourceSpec.parse("serial@/dev/ttyS0:mica2dot"))
                .isEqualTo(new SourceSpec.Serial("/dev/ttyS0", 19200));
        assertThat(SourceSpec.parse("SERIAL@/dev/ttyS0:MICA2")).isEqualTo(new SourceSpec.Serial("/dev/ttyS0", 57600));
        assertThat(SourceSpec.parse("serial@/dev/ttyUSB0:250000"))
                .isEqualTo(new SourceSpec.Serial("/dev/ttyUSB0", 250000));
    }

    @Test
    void portNamesMayContainColons() {
        String byPath = "/dev/serial/by-path/pci-0000:00:14.0-usb-0:2:1.0-port0";
        assertThat(SourceSpec.parse("serial@" + byPath)).isEqualTo(new SourceSpec.Serial(byPath, 57600));
        assertThat(SourceSpec.parse("serial@" + byPath + ":115200")).isEqualTo(new SourceSpec.Serial(byPath, 115200));
    }

    @Test
    void serialForwarder() {
        assertThat(SourceSpec.parse("sf@localhost:9001")).isEqualTo(new SourceSpec.Sf("localhost", 9001));
        assertThat(SourceSpec.parse("sf@10.0.0.7")).isEqualTo(new SourceSpec.Sf("10.0.0.7", 9002));
        assertThat(SourceSpec.parse("sf@[::1]:9001")).isEqualTo(new SourceSpec.Sf("::1", 9001));
        assertThat(new SourceSpec.Sf("::1", 9001).text()).isEqualTo("sf@[::1]:9001");
    }

    @Test
    void filesAreReplays() {
        assertThat(SourceSpec.parse("captures/walk.uart"))
                .isEqualTo(new SourceSpec.Replay(Path.of("captures/walk.uart")));
        assertThat(SourceSpec.parse("file:run@2/packets.jsonl"))
                .isEqualTo(new SourceSpec.Replay(Path.of("run@2/packets.jsonl")));
        assertThat(SourceSpec.parse("/data/run@2/capture.uart"))
                .isEqualTo(new SourceSpec.Replay(Path.of("/data/run@2/capture.uart")));
    }

    @Test
    void textRoundTrips() {
        for (String s : new String[] {"serial@/dev/ttyUSB0:57600", "sf@host:9001", "file:a/b.uart"}) {
            assertThat(SourceSpec.parse(s).text()).isEqualTo(s);
        }
    }

    @Test
    void badStringsSayWhatIsWrong() {
        assertThatThrownBy(() -> SourceSpec.parse("serial@:57600")).hasMessageContaining("needs a port");
        assertThatThrownBy(() -> SourceSpec.parse("serial@/dev/ttyUSB0:0")).hasMessageContaining("bad baud");
        assertThatThrownBy(() -> SourceSpec.parse("sf@host:99999")).hasMessageContaining("outside 1..65535");
        assertThatThrownBy(() -> SourceSpec.parse("sf@host:abc")).hasMessageContaining("bad TCP port 'abc'");
        assertThatThrownBy(() -> SourceSpec.parse("sf@:9002")).hasMessageContaining("needs a host");
        assertThatThrownBy(() -> SourceSpec.parse("sf@::1:9002")).hasMessageContaining("brackets");
        assertThatThrownBy(() -> SourceSpec.parse("network@host:10002"))
                .hasMessageContaining("unknown source kind 'network@'");
        assertThatThrownBy(() -> SourceSpec.parse("  ")).hasMessageContaining("empty source");
    }
}
