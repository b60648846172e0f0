package org.netconsole.link.record;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.time.Instant;
import java.time.LocalDateTime;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

class SessionRecorderTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    static byte[] exfilFrame(int seq) {
        Line line = new Line.Sample(Line.SampleKind.MAX, 10 * seq, 1, 2, 1000 + seq, 4, 5, 6);
        return FrameEncoder.encode(
                Packet.tinyos1(0x34, 0, 0x7D, new Message.Exfil(101, 0x8001, 1, 2, seq, line).encodePayload()));
    }

    /** Feeds frames 0..n-1 as the gateway does: bytes first, then the packets decoded from them. */
    static final class Feed {
        final SessionRecorder rec;
        final PacketDecoder decoder;
        final ByteArrayOutputStream stream = new ByteArrayOutputStream();
        final List<Long> chunkStarts = new ArrayList<>();

        Feed(SessionRecorder rec) {
            this.rec = rec;
            this.decoder = new PacketDecoder(rec::onPacket);
        }

        void frame(int seq, long timeMicros) {
            byte[] f = exfilFrame(seq);
            chunkStarts.add((long) stream.size());
            stream.writeBytes(f);
            rec.onBytes(f, 0, f.length, timeMicros);
            decoder.onBytes(f, 0, f.length, timeMicros);
        }
    }

    @Test
    void aFullDiskLeavesNoTornLineMarksTheHoleInBothFilesAndResumes() throws Exception {
        FullDisk disk = new FullDisk();
        List<RecorderHealth> changes = new ArrayList<>();
        Path folder = dir.resolve("rec");
        Feed feed;
        try (SessionRecorder rec = new SessionRecorder(folder, Clock.systemUTC(), disk)) {
            rec.addHealthListener(changes::add);
            feed = new Feed(rec);
            for (int i = 0; i < 100; i++) {
                feed.frame(i, 1_000_000L * (i + 1));
            }
            disk.setFree(5); // full: writes get 5 bytes in, then ENOSPC
            for (int i = 100; i < 200; i++) {
                feed.frame(i, 1_000_000L * (i + 1));
            }
            assertThat(rec.health().state()).isEqualTo(RecorderHealth.State.FAILING);
            assertThat(rec.health().line()).contains("REC FAILING", "No space left on device");
            disk.setFree(Long.MAX_VALUE);
            for (int i = 200; i < 300; i++) {
                feed.frame(i, 1_000_000L * (i + 1));
            }
            assertThat(rec.health().state()).isEqualTo(RecorderHealth.State.GAPS);
            assertThat(rec.health().packetsMissed()).isEqualTo(100);
        }
        assertThat(changes)
                .extracting(RecorderHealth::state)
                .containsExactly(RecorderHealth.State.FAILING, RecorderHealth.State.GAPS);

        // capture.uart: the stream with exactly the missed chunks cut out, and the sidecar says where
        byte[] stream = feed.stream.toByteArray();
        long holeStart = feed.chunkStarts.get(100);
        long holeEnd = feed.chunkStarts.get(200);
        byte[] expected = new byte[(int) (stream.length - (holeEnd - holeStart))];
        System.arraycopy(stream, 0, expected, 0, (int) holeStart);
        System.arraycopy(stream, (int) holeEnd, expected, (int) holeStart, (int) (stream.length - holeEnd));
        assertThat(Files.readAllBytes(folder.resolve(SessionRecorder.CAPTURE_FILE)))
                .isEqualTo(expected);
        List<String> notes = Files.readAllLines(folder.resolve(SessionRecorder.CAPTURE_GAPS_FILE));
        assertThat(notes).hasSize(1);
        RecordingGap g = RecordingGap.fromJson(JSON.readTree(notes.get(0)));
        assertThat(g.fileOffset()).isEqualTo(holeStart);
        assertThat(g.bytes()).isEqualTo(holeEnd - holeStart);
        assertThat(g.fromMicros()).isEqualTo(101_000_000L);
        assertThat(g.toMicros()).isEqualTo(200_000_000L);
        assertThat(g.error()).isEqualTo("No space left on device");

        // packets.jsonl: every line whole, the 100 missing packets replaced by one gap line where they were
        List<String> lines = Files.readAllLines(folder.resolve(SessionRecorder.DUMP_FILE));
        assertThat(lines).hasSize(201);
        List<Integer> seqs = new ArrayList<>();
        RecordingGap dumpGap = null;
        int gapAt = -1;
        for (int i = 0; i < lines.size(); i++) {
            JsonNode n = JSON.readTree(lines.get(i));
            RecordingGap rg = RecordingGap.fromJson(n);
            if (rg != null) {
                dumpGap = rg;
                gapAt = i;
            } else {
                seqs.add(n.path("fields").path("lineSeq").asInt());
            }
        }
        assertThat(gapAt).isEqualTo(100);
        assertThat(seqs).hasSize(200).startsWith(0, 1).contains(99, 200).doesNotContain(100, 150, 199);
        assertThat(dumpGap.packets()).isEqualTo(100);
        assertThat(dumpGap.bytes()).isEqualTo(holeEnd - holeStart);
        assertThat(dumpGap.fromMicros()).isEqualTo(101_000_000L);
        assertThat(dumpGap.toMicros()).isEqualTo(200_000_000L);
    }

    @Test
    void aDiskStillFullAtTheEndMarksTheHoleWhenClosingFrees() throws Exception {
        FullDisk disk = new FullDisk();
        Path folder = dir.resolve("rec");
        SessionRecorder rec = new SessionRecorder(folder, Clock.fixed(Instant.ofEpochSecond(5), ZoneOffset.UTC), disk);
        Feed feed = new Feed(rec);
        feed.frame(0, 0);
        disk.setFree(0);
        feed.frame(1, 0);
        feed.frame(2, 0);
        disk.setFree(Long.MAX_VALUE); // e.g. the operator deleted something, then stopped the recording
        rec.close();
        assertThat(rec.health().state()).isEqualTo(RecorderHealth.State.GAPS);
        assertThat(rec.health().notesPending()).isZero();
        List<String> lines = Files.readAllLines(folder.resolve(SessionRecorder.DUMP_FILE));
        assertThat(lines).hasSize(2);
        RecordingGap g = RecordingGap.fromJson(JSON.readTree(lines.get(1)));
        assertThat(g.packets()).isEqualTo(2);
        assertThat(g.fromMicros()).isEqualTo(5_000_000L);
        RecordingGap c = RecordingGap.fromJson(
                JSON.readTree(Files.readAllLines(folder.resolve(SessionRecorder.CAPTURE_GAPS_FILE))
                        .get(0)));
        assertThat(c.fileOffset()).isEqualTo(exfilFrame(0).length);
        assertThat(c.bytes()).isEqualTo(exfilFrame(1).length + exfilFrame(2).length);
    }

    @Test
    void recordersStartedAtTheSameInstantNeverShareAFolder() throws Exception {
        int n = 50;
        LocalDateTime now = LocalDateTime.of(2026, 12, 13, 10, 42, 0);
        CyclicBarrier start = new CyclicBarrier(n);
        ExecutorService pool = Executors.newFixedThreadPool(n);
        try {
            List<Future<Path>> made = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                made.add(pool.submit(() -> {
                    start.await(10, TimeUnit.SECONDS);
                    return SessionRecorder.newFolder(dir, now);
                }));
            }
            Set<Path> folders = new HashSet<>();
            for (Future<Path> f : made) {
                folders.add(f.get(20, TimeUnit.SECONDS));
            }
            assertThat(folders).hasSize(n);
            assertThat(folders)
                    .contains(
                            dir.resolve("2026-12-13T10-42-00"),
                            dir.resolve("2026-12-13T10-42-00-2"),
                            dir.resolve("2026-12-13T10-42-00-50"));
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void inNewFolderRecordersInOneSecondGetTheirOwnFiles() throws Exception {
        int n = 20;
        CyclicBarrier start = new CyclicBarrier(n);
        ExecutorService pool = Executors.newFixedThreadPool(n);
        try {
            List<Future<SessionRecorder>> made = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                made.add(pool.submit(() -> {
                    start.await(10, TimeUnit.SECONDS);
                    return SessionRecorder.inNewFolder(dir);
                }));
            }
            Set<Path> folders = new HashSet<>();
            for (Future<SessionRecorder> f : made) {
                try (SessionRecorder r = f.get(20, TimeUnit.SECONDS)) {
                    byte[] b = exfilFrame(1);
                    r.onBytes(b, 0, b.length);
                    folders.add(r.folder());
                }
            }
            assertThat(folders).hasSize(n);
            for (Path p : folders) {
                assertThat(Files.size(p.resolve(SessionRecorder.CAPTURE_FILE))).isEqualTo(exfilFrame(1).length);
            }
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void healthLinesSayWhatHappened() {
        RecorderHealth failing =
                new RecorderHealth(RecorderHealth.State.FAILING, dir, "No space left on device", 1, 61_234, 1_988, 2);
        assertThat(failing.line())
                .isEqualTo("REC FAILING (No space left on device): losing data, 61,234 bytes and"
                        + " 1,988 packets missed so far, retrying");
        assertThat(failing.changeLine()).startsWith("error: recording in " + dir + " FAILING");
        RecorderHealth gaps =
                new RecorderHealth(RecorderHealth.State.GAPS, dir, "No space left on device", 1, 61_234, 1_988, 0);
        assertThat(gaps.line()).isEqualTo("REC 1 gap: 61,234 bytes and 1,988 packets missed (No space left on device)");
        assertThat(Arrays.asList(RecorderHealth.State.values())).hasSize(3);
    }
}
