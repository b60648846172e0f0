package org.netconsole.core.msg;

import static org.assertj.core.api.Assertions.assertThat;

import java.lang.reflect.RecordComponent;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/**
 * The layout table is the one definition of each message and line: its fields tile the payload as
 * PROTOCOL.md lays it out, the records' components are its fields in its order, and every value a
 * record encodes is where the table says, read back by the table.
 */
class MessageTypeTest {
    private static final Map<MessageType, Class<?>> RECORDS = Map.of(
            MessageType.NAV_PING,
            Message.NavPing.class,
            MessageType.NAV_PING_REPLY,
            Message.NavPingReply.class,
            MessageType.NAV_DUMP,
            Message.NavDump.class,
            MessageType.NAV_DUMP_ACK,
            Message.NavDumpAck.class,
            MessageType.EXFIL,
            Message.Exfil.class,
            MessageType.TELEMETRY,
            Message.Telemetry.class,
            MessageType.CONTROL,
            Message.Control.class,
            MessageType.CONTROL_ACK,
            Message.ControlAck.class);

    @Test
    void fieldsTileEachPayloadAsTheProtocolLaysItOut() {
        Map<MessageType, Integer> protocolLength = Map.of(
                MessageType.NAV_PING,
                6,
                MessageType.NAV_PING_REPLY,
                5,
                MessageType.NAV_DUMP,
                22,
                MessageType.NAV_DUMP_ACK,
                7,
                MessageType.EXFIL,
                24,
                MessageType.TELEMETRY,
                18,
                MessageType.CONTROL,
                10,
                MessageType.CONTROL_ACK,
                6);
        for (MessageType t : MessageType.values()) {
            int at = 0;
            for (Field f : t.fields().list()) {
                assertThat(f.offset()).as("%s.%s", t, f.name()).isEqualTo(at);
                at += f.width();
            }
            if (t.lineAt() >= 0) {
                assertThat(t.lineAt()).isEqualTo(at);
                at += Line.SIZE;
            }
            assertThat(at).as("%s", t).isEqualTo(protocolLength.get(t)).isEqualTo(t.length());
            assertThat(MessageType.of(t.am())).isSameAs(t);
            assertThat(MessageCodec.typeName(t.am())).isEqualTo(t.name());
        }
        for (LineLayout l : LineLayout.values()) {
            int at = LineLayout.TICK.offset() + LineLayout.TICK.width();
            for (Field f : l.fields().list()) {
                assertThat(f.offset()).as("%s.%s", l, f.name()).isEqualTo(at);
                at += f.width();
            }
            assertThat(at).isLessThanOrEqualTo(Line.SIZE);
            assertThat(LineLayout.of(l.kind())).isSameAs(l);
        }
    }

    @Test
    void theRecordsComponentsAreTheTablesFieldsInItsOrder() {
        for (MessageType t : MessageType.values()) {
            List<String> names = new ArrayList<>();
            for (Field f : t.fields().list()) {
                if (f.min() != f.max()
                        && !(t == MessageType.TELEMETRY && f.name().equals("n"))) {
                    names.add(f.name()); // a reserved byte and the neighbour count are no components
                }
            }
            if (t.lineAt() >= 0) {
                names.add(MessageType.LINE);
            }
            if (t == MessageType.TELEMETRY) {
                names.add(MessageType.NEIGHBOURS);
            }
            assertThat(components(RECORDS.get(t))).as("%s", t).isEqualTo(names);
        }
        assertThat(components(Line.Header.class)).isEqualTo(names("tick", LineLayout.HEADER));
        assertThat(components(Line.Sample.class)).isEqualTo(names("sampleKind", "tick", LineLayout.MAX));
        assertThat(components(Line.Event.class)).isEqualTo(names("tick", LineLayout.EVENT));
        assertThat(components(Message.Neighbour.class))
                .isEqualTo(MessageType.NEIGHBOUR.stream().map(Field::name).toList());
    }

    private static List<String> components(Class<?> record) {
        return Arrays.stream(record.getRecordComponents())
                .map(RecordComponent::getName)
                .toList();
    }

    private static List<String> names(String first, LineLayout l) {
        return names(first, null, l);
    }

    private static List<String> names(String first, String second, LineLayout l) {
        List<String> n = new ArrayList<>(List.of(first));
        if (second != null) {
            n.add(second);
        }
        l.fields().list().forEach(f -> n.add(f.name()));
        return n;
    }

    @Test
    void everyValueARecordEncodesIsWhereTheTableReadsIt() throws Exception {
        SplittableRandom rnd = new SplittableRandom(16);
        for (int i = 0; i < 2000; i++) {
            Message.Exfil x = new Message.Exfil(
                    rnd.nextInt(65536),
                    rnd.nextInt(65536),
                    rnd.nextInt(256),
                    rnd.nextInt(256),
                    rnd.nextInt(65536),
                    new Line.Sample(
                            Line.SampleKind.RAW,
                            rnd.nextInt(1 << 24),
                            rnd.nextInt(-32768, 32768),
                            rnd.nextInt(-32768, 32768),
                            rnd.nextInt(-32768, 32768),
                            rnd.nextInt(-32768, 32768),
                            rnd.nextInt(-32768, 32768),
                            rnd.nextInt(-32768, 32768)));
            byte[] p = x.encodePayload();
            long[] expected = {x.origin(), x.navmote(), x.session(), x.hops(), x.lineSeq()};
            for (int k = 0; k < expected.length; k++) {
                assertThat(MessageType.EXFIL.fields().get(k).read(p, 0)).isEqualTo(expected[k]);
            }
            Line.Sample s = (Line.Sample) x.line();
            long[] channels = {s.ax(), s.ay(), s.az(), s.mx(), s.my(), s.mz()};
            for (int k = 0; k < channels.length; k++) {
                assertThat(LineLayout.RAW.fields().get(k).read(p, MessageType.EXFIL.lineAt()))
                        .isEqualTo(channels[k]);
            }
            assertThat(LineLayout.TICK.read(p, MessageType.EXFIL.lineAt())).isEqualTo(s.tick());
            assertThat(MessageCodec.decode(MessageType.EXFIL.am(), p)).isEqualTo(x);
        }
        Message.Telemetry t = new Message.Telemetry(
                7,
                0xFFFF,
                2,
                0x0F,
                9,
                0xFFFFFFFFL,
                -32768,
                32767,
                5,
                List.of(new Message.Neighbour(0x8001, 200), new Message.Neighbour(3, 0)));
        byte[] p = t.encodePayload();
        assertThat(MessageType.TELEMETRY.fields().get(5).read(p, 0)).isEqualTo(0xFFFFFFFFL);
        assertThat(MessageType.TELEMETRY.fields().get(6).read(p, 0)).isEqualTo(-32768);
        assertThat(MessageType.TELEMETRY.fields().get(9).read(p, 0)).isEqualTo(2);
        assertThat(MessageType.NEIGHBOUR.get(0).read(p, 18 + 3)).isEqualTo(3);
        assertThat(MessageCodec.decode(t.am(), p)).isEqualTo(t);
    }

    @Test
    void theTableNamesWhatIsWrongWithAPayload() {
        byte[] dump = new Message.NavDump(0x8001, 1, 5, new Line.Event(10, 3)).encodePayload();
        assertThat(MessageType.NAV_DUMP.problem(dump, 0, dump.length)).isNull();
        dump[3] = 1;
        assertThat(MessageType.NAV_DUMP.problem(dump, 0, dump.length)).isEqualTo("reserved byte is not 0");
        dump[3] = 0;
        dump[6 + 4] = 9;
        assertThat(MessageType.NAV_DUMP.problem(dump, 0, dump.length))
                .isEqualTo("bad line: event code 9 is outside 1..3");
        dump[6 + 15] = 1;
        assertThat(MessageType.NAV_DUMP.problem(dump, 0, dump.length))
                .isEqualTo("bad line: event line has non-zero padding");
        dump[6] = 'x';
        assertThat(MessageType.NAV_DUMP.problem(dump, 0, dump.length)).isEqualTo("bad line: unknown line kind 0x78");
        assertThat(MessageType.NAV_PING.problem(new byte[7], 0, 7)).isEqualTo("payload of 7 bytes, expected 6");
        byte[] tel = new byte[18 + 3];
        tel[17] = 1;
        assertThat(MessageType.TELEMETRY.problem(tel, 0, tel.length)).isNull();
        tel[17] = 4;
        assertThat(MessageType.TELEMETRY.problem(tel, 0, tel.length))
                .isEqualTo("TELEMETRY lists 4 neighbours, at most 3 allowed");
        tel[17] = 2;
        assertThat(MessageType.TELEMETRY.problem(tel, 0, tel.length)).isEqualTo("payload of 21 bytes, expected 24");
        assertThat(MessageType.TELEMETRY.problem(tel, 0, 17)).isEqualTo("TELEMETRY needs at least 18 bytes, got 17");
        byte[] header = new Line.Header(0, 0x8001, 3000, 0, 0, 0).encode();
        header[6] = 0;
        header[7] = 0;
        assertThat(LineLayout.problem(header, 0)).isEqualTo("rateCentiHz 0 is outside 1..65535");
    }
}
