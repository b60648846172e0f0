package org.netconsole.core.wire;

/**
 * What the frame decoder has seen so far; an immutable snapshot.
 *
 * @param bytes           every byte fed in
 * @param frames          frames with a good CRC (packets, packets-with-ack and acks)
 * @param packets         packets decoded from those frames
 * @param crcErrors       frames whose CRC did not match (also a frame cut by an escape before the flag)
 * @param oversize        frames longer than {@value FrameDecoder#MAX_FRAME} unescaped bytes, discarded
 * @param unknownProtocol good-CRC frames with a protocol (or TinyOS 2.x dispatch) byte we do not know
 * @param malformed       good-CRC frames whose header does not fit their length
 * @param shortFrames     frames of fewer than 4 unescaped bytes, ignored
 * @param noiseBytes      bytes outside any frame (line noise before the first flag)
 */
public record DecoderCounters(
        long bytes,
        long frames,
        long packets,
        long crcErrors,
        long oversize,
        long unknownProtocol,
        long malformed,
        long shortFrames,
        long noiseBytes) {

    public static final DecoderCounters ZERO = new DecoderCounters(0, 0, 0, 0, 0, 0, 0, 0, 0);

    /** Frames that were thrown away for any reason. */
    public long badFrames() {
        return crcErrors + oversize + unknownProtocol + malformed;
    }

    public DecoderCounters plus(DecoderCounters o) {
        return new DecoderCounters(
                bytes + o.bytes,
                frames + o.frames,
                packets + o.packets,
                crcErrors + o.crcErrors,
                oversize + o.oversize,
                unknownProtocol + o.unknownProtocol,
                malformed + o.malformed,
                shortFrames + o.shortFrames,
                noiseBytes + o.noiseBytes);
    }
}
