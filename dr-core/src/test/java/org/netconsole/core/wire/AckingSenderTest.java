package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

class AckingSenderTest {
    private final ScheduledExecutorService scheduler = Executors.newSingleThreadScheduledExecutor();
    private final List<Frame> written = Collections.synchronizedList(new ArrayList<>());

    @AfterEach
    void stop() {
        scheduler.shutdownNow();
    }

    private AckingSender sender(Duration timeout) {
        FrameDecoder d = new FrameDecoder(written::add);
        return new AckingSender(Dialect.TINYOS1, frame -> d.feed(frame), scheduler, timeout, 3);
    }

    @Test
    void ackCompletesTheSendAndTheNextPacketGetsANewToken() throws Exception {
        AckingSender s = sender(Duration.ofSeconds(5));
        Packet p = Packet.tinyos1(0x36, 0xFFFF, 0x7D, new byte[10]);
        var first = s.send(p);
        var second = s.send(p);
        assertThat(written).hasSize(1); // one outstanding at a time
        Frame sent = written.get(0);
        assertThat(sent.kind()).isEqualTo(Frame.Kind.PACKET_ACK);
        s.onFrame(new Frame(0, 0, Frame.Kind.ACK, Dialect.TINYOS1, sent.token(), null));
        assertThat(first.get(1, TimeUnit.SECONDS).acked()).isTrue();
        assertThat(first.get().attempts()).isEqualTo(1);
        assertThat(written).hasSize(2);
        assertThat(written.get(1).token()).isNotEqualTo(sent.token());
        s.onFrame(
                new Frame(0, 0, Frame.Kind.ACK, Dialect.TINYOS1, written.get(1).token(), null));
        assertThat(second.get(1, TimeUnit.SECONDS).acked()).isTrue();
    }

    @Test
    void missingAckIsRetriedThreeTimesThenReported() throws Exception {
        AckingSender s = sender(Duration.ofMillis(20));
        var result = s.send(Packet.tinyos2(0x36, 0x0101, 0, 0x7D, new byte[10])).get(5, TimeUnit.SECONDS);
        assertThat(result.acked()).isFalse();
        assertThat(result.attempts()).isEqualTo(4);
        assertThat(written).hasSize(4).allSatisfy(f -> assertThat(f.dialect()).isEqualTo(Dialect.TINYOS1));
        assertThat(written).extracting(Frame::token).containsOnly(result.token());
    }

    @Test
    void ackWithAnotherTokenIsIgnored() {
        AckingSender s = sender(Duration.ofSeconds(5));
        var f = s.send(Packet.tinyos1(0x36, 1, 0x7D, new byte[1]));
        s.onFrame(
                new Frame(0, 0, Frame.Kind.ACK, Dialect.TINYOS1, written.get(0).token() + 1, null));
        assertThat(f).isNotDone();
    }
}
