package org.netconsole.link.sf;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.Packet;

/**
 * Any packet survives SF bytes and the re-framing into the serial stream unchanged (2.x payloads up
 * to 245 bytes: the serial decoder keeps frames of at most 256 unescaped bytes).
 */
class SfPacketsPropertyTest {

    @Provide
    Arbitrary<Packet> packets() {
        Arbitrary<Integer> u8 = Arbitraries.integers().between(0, 0xFF);
        Arbitrary<Integer> u16 = Arbitraries.integers().between(0, 0xFFFF);
        Arbitrary<Packet> v1 = Combinators.combine(
                        u8, u16, u8, Arbitraries.bytes().array(byte[].class).ofMaxSize(29))
                .as(Packet::tinyos1);
        Arbitrary<Packet> v2 = Combinators.combine(
                        u8,
                        u16,
                        u16,
                        u8,
                        Arbitraries.bytes().array(byte[].class).ofMaxSize(245))
                .as(Packet::tinyos2);
        return Arbitraries.oneOf(v1, v2);
    }

    @Property
    void roundTrip(@ForAll("packets") Packet p) {
        SfVersion v = p.dialect() == Dialect.TINYOS1 ? SfVersion.V1 : SfVersion.V2;
        byte[] sf = SfPackets.toSf(p);
        assertThat(sf.length).isBetween(1, SfConnection.MAX_PACKET);
        assertThat(SfPackets.parse(v, sf)).isEqualTo(p);
        List<Frame> frames = new ArrayList<>();
        new FrameDecoder(frames::add).feed(SfPackets.toFrame(v, sf));
        assertThat(frames).singleElement().extracting(Frame::packet).isEqualTo(p);
    }
}
