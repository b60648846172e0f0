package org.netconsole.bench;

import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.infra.Blackhole;

/**
 * TinyOS 1.x's {@code net.tinyos.packet.Packetizer}, loaded from a directory of TinyOS classes
 * (none of its code is in this project) and driven over a capture file: {@code serial@FILE} through
 * the file-backed {@code SerialByteSource} stand-in that docs/PERFORMANCE.md describes (it reads the
 * file byte by byte as StreamByteSource reads a port, then ends with an IOException).
 */
@State(Scope.Benchmark)
public class TinyOsPacketizer {
    private URLClassLoader loader;
    private Method build;
    private Method openSource;
    private Method readFramed;
    private Method open;
    private Method readPacket;
    private Method close;
    private byte[] sentinel;
    private Path file;

    @Setup(Level.Trial)
    public void load(DecodeBenchmark b) throws Exception {
        load(b.tinyos, b.captureBytesArray());
    }

    /** Loads the TinyOS classes from {@code dir} and writes {@code capture} to a file for them. */
    void load(String dir, byte[] capture) throws Exception {
        if (dir.isEmpty()) {
            throw new IllegalStateException("no TinyOS classes: run with -p tinyos=DIR (docs/PERFORMANCE.md)");
        }
        loader = new URLClassLoader(new URL[] {Path.of(dir).toUri().toURL()}, null);
        Class<?> buildSource = loader.loadClass("net.tinyos.packet.BuildSource");
        Class<?> packetizer = loader.loadClass("net.tinyos.packet.Packetizer");
        build = buildSource.getMethod("makePacketSource", String.class);
        openSource = packetizer.getDeclaredMethod("openSource");
        openSource.setAccessible(true);
        readFramed = packetizer.getDeclaredMethod("readFramedPacket");
        readFramed.setAccessible(true);
        Class<?> source = loader.loadClass("net.tinyos.packet.PacketSource");
        open = source.getMethod("open", loader.loadClass("net.tinyos.util.Messenger"));
        readPacket = source.getMethod("readPacket");
        close = source.getMethod("close");
        sentinel = (byte[]) loader.loadClass("net.tinyos.packet.SerialByteSource")
                .getField("SENTINEL")
                .get(null);
        file = Files.createTempFile("packetizer", ".uart");
        Files.write(file, capture);
    }

    long readAll(Blackhole bh) throws Exception {
        Object p = build.invoke(null, "serial@" + file + ":57600");
        openSource.invoke(p);
        long n = 0;
        try {
            while (true) {
                byte[] packet = (byte[]) readFramed.invoke(p);
                int from = (packet[0] & 0xFF) == 0x41 ? 2 : 1;
                bh.consume(Arrays.copyOfRange(packet, from, packet.length)); // as Packetizer.run hands it up
                n++;
            }
        } catch (InvocationTargetException endOfCapture) {
            return n;
        }
    }

    /**
     * The Packetizer as TinyOS's tools use it: opened as a PacketSource (its reader thread frames
     * and queues, this thread takes each packet with readPacket, as Listen and SerialForwarder do),
     * until the sentinel frame the file stand-in appends.
     */
    long readThreaded(Blackhole bh) throws Exception {
        Object p = build.invoke(null, "serial@" + file + ":57600");
        open.invoke(p, (Object) null);
        long n = 0;
        try {
            while (true) {
                byte[] packet = (byte[]) readPacket.invoke(p);
                if (Arrays.equals(packet, sentinel)) {
                    return n;
                }
                bh.consume(packet);
                n++;
            }
        } finally {
            close.invoke(p);
        }
    }

    @TearDown(Level.Trial)
    public void close() throws Exception {
        loader.close();
        Files.deleteIfExists(file);
    }
}
