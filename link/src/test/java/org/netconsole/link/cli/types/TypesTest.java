package org.netconsole.link.cli.types;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import org.junit.jupiter.api.Test;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.link.IoReason;
import picocli.CommandLine.TypeConversionException;

/** The shared option types: what each accepts and the one-line message for what it does not. */
class TypesTest {

    private static void bad(ParsingConverter<?> c, String text, String message) {
        assertThatThrownBy(() -> c.convert(text))
                .isInstanceOf(TypeConversionException.class)
                .hasMessageContaining(message);
    }

    @Test
    void eastNorth() {
        assertThat(new EastNorth.Converter().convert(" 12.5 , -3 ")).isEqualTo(new EastNorth(12.5, -3));
        bad(new EastNorth.Converter(), "1;2", "expected E,N");
        bad(new EastNorth.Converter(), "1,NaN", "not '1,NaN'");
        bad(new EastNorth.Converter(), "1,2,3", "expected E,N");
    }

    @Test
    void controlPoint() {
        ControlPointArg c = new ControlPointArg.Converter().convert("312.5:40,-3");
        assertThat(c.timeS()).isEqualTo(312.5);
        assertThat(c.place()).isEqualTo(new EastNorth(40, -3));
        assertThat(c.text()).isEqualTo("312.5:40,-3");
        bad(new ControlPointArg.Converter(), "12", "expected T:E,N");
        bad(new ControlPointArg.Converter(), "x:1,2", "time must be seconds");
        bad(new ControlPointArg.Converter(), "-3:1,2", "0 or more");
        bad(new ControlPointArg.Converter(), "Infinity:1,2", "time must be seconds");
        bad(new ControlPointArg.Converter(), "5:1;2", "expected E,N");
    }

    @Test
    void paceChange() {
        assertThat(new PaceChangeArg.Converter().convert("40:1.3")).isEqualTo(new PaceChangeArg(40, 1.3));
        bad(new PaceChangeArg.Converter(), "40", "expected S:PACE");
        bad(new PaceChangeArg.Converter(), "40:0", "expected S:PACE");
        bad(new PaceChangeArg.Converter(), "-1:1", "expected S:PACE");
    }

    @Test
    void portOrOff() {
        assertThat(new PortOrOff.Converter().convert("9001").port()).isEqualTo(9001);
        assertThat(new PortOrOff.Converter().convert("0").port()).isZero();
        assertThat(new PortOrOff.Converter().convert("OFF").off()).isTrue();
        bad(new PortOrOff.Converter(), "65536", "0..65535");
        bad(new PortOrOff.Converter(), "-1", "0..65535");
        bad(new PortOrOff.Converter(), "nine", "'nine'");
    }

    @Test
    void navMoteId() {
        assertThat(new NavMoteId.Converter().convert("0x8001").address()).isEqualTo(0x8001);
        assertThat(new NavMoteId.Converter().convert("32769").address()).isEqualTo(0x8001);
        assertThat(new NavMoteId(0x80ff)).hasToString("0x80ff");
        bad(new NavMoteId.Converter(), "8001", "did you mean 0x8001?");
        bad(new NavMoteId.Converter(), "101", "0x8000..0x80FF");
        bad(new NavMoteId.Converter(), "0x8100", "0x8000..0x80FF");
        bad(new NavMoteId.Converter(), "nav", "'nav'");
    }

    @Test
    void nodeId() {
        assertThat(new NodeId.Converter().convert("101").address()).isEqualTo(101);
        assertThat(new NodeId.Converter().convert("0x65").address()).isEqualTo(101);
        assertThat(new NodeId.Converter().convert("All").all()).isTrue();
        assertThat(NodeId.ALL.address()).isEqualTo(0xFFFF);
        bad(new NodeId.Converter(), "10000", "0..9999");
        bad(new NodeId.Converter(), "abc", "'abc'");
    }

    @Test
    void sessionId() {
        SessionId s = new SessionId.Converter().convert("8001-1");
        assertThat(s.matches(new SessionKey(0x8001, 1))).isTrue();
        assertThat(s.matches(new SessionKey(0x8001, 2))).isFalse();
        assertThat(new SessionId.Converter().convert("0x8001-01")).isEqualTo(s);
        assertThat(new SessionId.Converter().convert("8001-255").session()).isEqualTo(255);
        assertThat(s).hasToString(new SessionKey(0x8001, 1).label());
        bad(new SessionId.Converter(), "8001", "e.g. 8001-1");
        bad(new SessionId.Converter(), "8001-256", "0..255");
        bad(new SessionId.Converter(), "zz-1", "NAVMOTE-SESSION");
    }

    @Test
    void yawPitchRoll() {
        assertThat(new YawPitchRoll.Converter().convert("5, 2,-1")).isEqualTo(new YawPitchRoll(5, 2, -1));
        bad(new YawPitchRoll.Converter(), "1,2", "YAW,PITCH,ROLL");
        bad(new YawPitchRoll.Converter(), "0,95,0", "-90..90");
    }

    @Test
    void numbers() {
        assertThat(new Numbers.Finite().convert("-3.5")).isEqualTo(-3.5);
        bad(new Numbers.Finite(), "1e309", "'1e309' is not a finite number");
        bad(new Numbers.Finite(), "NaN", "not a finite number");
        bad(new Numbers.Finite(), "abc", "'abc' is not a number");
        bad(new Numbers.Positive(), "0", "not above 0");
        bad(new Numbers.NonNegative(), "-0.1", "negative");
        bad(new Numbers.Fraction(), "1", "0..1");
        assertThat(new Numbers.Angle().convert("360")).isEqualTo(360.0);
        bad(new Numbers.Angle(), "400", "-180..360 degrees");
        assertThat(new Numbers.WeinbergK().convert("0.9")).isEqualTo(0.9); // warned by the command, not refused
        bad(new Numbers.WeinbergK(), "50", "not a Weinberg K");
        assertThat(Numbers.integer("0xFF", 1, 255, "a byte")).isEqualTo(255);
        assertThatThrownBy(() -> Numbers.integer("256", 1, 255, "a byte 1..255"))
                .hasMessage("256 is not a byte 1..255");
    }

    @Test
    void choices() {
        assertThat(new TrajectoryFormat.Converter().convert("GeoJSON")).isEqualTo(TrajectoryFormat.GEOJSON);
        bad(new TrajectoryFormat.Converter(), "kml", "expected csv or geojson");
        assertThat(new Choices.DialectConverter().convert("TinyOS2"))
                .isEqualTo(org.netconsole.core.wire.Dialect.TINYOS2);
        bad(new Choices.DialectConverter(), "tinyos3", "expected tinyos1 or tinyos2");
        assertThat(new Choices.MethodConverter().convert("Circle"))
                .isEqualTo(org.netconsole.core.heading.CompassCalibrator.Method.CIRCLE);
        bad(new Choices.MethodConverter(), "conic", "expected circle, percentile or ellipse");
        assertThat(new CalibrationArg.Converter().convert("AUTO")).isEqualTo(CalibrationArg.AUTO);
        assertThat(new CalibrationArg.Converter().convert("none")).isEqualTo(CalibrationArg.NONE);
        bad(new CalibrationArg.Converter(), "/nonexistent/compass.json", "/nonexistent/compass.json: no such file");
    }

    @Test
    void whyAFileCannotBeRead() {
        assertThat(IoReason.of(new AccessDeniedException("a.uart"))).isEqualTo("permission denied");
        assertThat(IoReason.of(new NoSuchFileException("a.uart"))).isEqualTo("no such file");
        assertThat(IoReason.of(new FileSystemException("a.uart", null, "Input/output error")))
                .isEqualTo("input/output error");
        // writing: what is missing is the folder; a write that fails says why in the system's words
        assertThat(IoReason.ofWrite(new NoSuchFileException("/data/out/.netconsole-x.tmp")))
                .isEqualTo("no such folder");
        assertThat(IoReason.ofWrite(new java.io.IOException("No space left on device")))
                .isEqualTo("No space left on device");
        assertThat(IoReason.ofWrite(new FileSystemException("/data/x.tmp", null, "Read-only file system")))
                .isEqualTo("Read-only file system");
        assertThat(IoReason.ofWrite(new java.io.IOException())).isEqualTo("IOException");
    }

    @Test
    void plurals() {
        assertThat(Plural.of(1, "line")).isEqualTo("1 line");
        assertThat(Plural.of(0, "line")).isEqualTo("0 lines");
        assertThat(Plural.of(2, "control point")).isEqualTo("2 control points");
        assertThat(Plural.of(1, "copy", "copies")).isEqualTo("1 copy");
        assertThat(Plural.of(3, "copy", "copies")).isEqualTo("3 copies");
    }
}
