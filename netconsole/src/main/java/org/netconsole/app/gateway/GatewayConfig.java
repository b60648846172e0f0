package org.netconsole.app.gateway;

import java.net.InetAddress;
import java.time.Duration;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.sf.SfPlatform;
import org.netconsole.link.sf.SfVersion;

/**
 * How a gateway serves its serial link.
 *
 * @param bind             address the SerialForwarder ports listen on (loopback unless told)
 * @param sf1Port          TinyOS 1.x SerialForwarder port; 0 = any free port, -1 = not served
 * @param sf2Port          TinyOS 2.x SerialForwarder port; 0 = any free port, -1 = not served
 * @param allowWrite       whether packets from clients go to the serial port
 * @param writeDialect     dialect of the frames written to the motes (PROTOCOL.md: 1.x by default)
 * @param queuePackets     per-client queue; when full, packets for that client are dropped and counted
 * @param platform         TinyOS 1.x platform id announced by the '!' handshake
 * @param maxClients       connections beyond this are refused (each client costs two threads)
 * @param handshakeTimeout a client that has not finished its handshake by then is dropped
 * @param stallTimeout     a client whose queue stays full with nothing written for this long is dropped
 */
public record GatewayConfig(
        InetAddress bind,
        int sf1Port,
        int sf2Port,
        boolean allowWrite,
        Dialect writeDialect,
        int queuePackets,
        int platform,
        int maxClients,
        Duration handshakeTimeout,
        Duration stallTimeout) {

    public static final int OFF = -1;

    /**
     * Default queue: 4096 packets, about 6 s of the densest traffic a 57600-baud link can carry
     * (5760 bytes/s; the smallest 1.x frame is 9 bytes, so at most 640 frames/s). A client that
     * stalls for longer than that loses packets; one that keeps up never does.
     */
    public static final int DEFAULT_QUEUE = 4096;
    /**
     * Largest per-client queue: about 100 s of the densest 57600-baud traffic, at most 17 MB per
     * client when every packet is 255 bytes. Queues take memory as they fill.
     */
    public static final int MAX_QUEUE = 65536;

    public GatewayConfig {
        checkPort("sf1", sf1Port);
        checkPort("sf2", sf2Port);
        if (sf1Port == OFF && sf2Port == OFF) {
            throw new IllegalArgumentException("the gateway must serve at least one SerialForwarder version");
        }
        if (sf1Port > 0 && sf1Port == sf2Port) {
            throw new IllegalArgumentException(
                    "the 1.x and 2.x SerialForwarder ports must differ (both " + sf1Port + ")");
        }
        if (queuePackets < 1 || queuePackets > MAX_QUEUE) {
            throw new IllegalArgumentException(
                    "client queue must hold 1.." + MAX_QUEUE + " packets, not " + queuePackets);
        }
        if (maxClients < 1) {
            throw new IllegalArgumentException("max clients must be at least 1");
        }
    }

    private static void checkPort(String name, int p) {
        if (p < OFF || p > 65535) {
            throw new IllegalArgumentException(name + " port " + p + " is outside 0..65535");
        }
    }

    /** Both versions on their TinyOS default ports, loopback, read-only. */
    public static GatewayConfig defaults() {
        return new GatewayConfig(
                InetAddress.getLoopbackAddress(),
                SfVersion.V1.defaultPort(),
                SfVersion.V2.defaultPort(),
                false,
                Dialect.TINYOS1,
                DEFAULT_QUEUE,
                SfPlatform.MICA2,
                64,
                Duration.ofSeconds(5),
                Duration.ofSeconds(30));
    }

    public int port(SfVersion v) {
        return v == SfVersion.V1 ? sf1Port : sf2Port;
    }

    public GatewayConfig withPorts(int sf1, int sf2) {
        return new GatewayConfig(
                bind,
                sf1,
                sf2,
                allowWrite,
                writeDialect,
                queuePackets,
                platform,
                maxClients,
                handshakeTimeout,
                stallTimeout);
    }

    public GatewayConfig withBind(InetAddress address) {
        return new GatewayConfig(
                address,
                sf1Port,
                sf2Port,
                allowWrite,
                writeDialect,
                queuePackets,
                platform,
                maxClients,
                handshakeTimeout,
                stallTimeout);
    }

    public GatewayConfig withWrite(boolean allow, Dialect dialect) {
        return new GatewayConfig(
                bind,
                sf1Port,
                sf2Port,
                allow,
                dialect,
                queuePackets,
                platform,
                maxClients,
                handshakeTimeout,
                stallTimeout);
    }

    public GatewayConfig withQueue(int packets) {
        return new GatewayConfig(
                bind,
                sf1Port,
                sf2Port,
                allowWrite,
                writeDialect,
                packets,
                platform,
                maxClients,
                handshakeTimeout,
                stallTimeout);
    }

    public GatewayConfig withTimeouts(Duration handshake, Duration stall) {
        return new GatewayConfig(
                bind, sf1Port, sf2Port, allowWrite, writeDialect, queuePackets, platform, maxClients, handshake, stall);
    }
}
