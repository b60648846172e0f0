package org.netconsole.app.link;

import com.fazecast.jSerialComm.SerialPort;
import com.fazecast.jSerialComm.SerialPortInvalidPortException;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.source.SourceStatus.State;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.util.stream.Collectors;

/**
 * A serial port through jSerialComm: any baud, 8N1, no flow control (PROTOCOL.md section 1).
 *
 * <p>{@link #start} opens the port at once, so a missing or busy port is a clear error there. After
 * that the reader thread owns the link: when the port disappears or a read fails (USB unplug) it
 * reports {@code RECONNECTING}, retries with {@link ReconnectPolicy} backoff and reports
 * {@code CONNECTED} again when the port comes back; bytes received meanwhile are simply not there.
 * The port is looked up by name on every attempt, because a re-plugged adapter, or a restarted
 * socat, may put the same name on a different device node (jSerialComm resolves symlinks such as
 * /tmp/ttyV0 to /dev/pts/N when it opens them).
 *
 * <p>Threads: the sink is called on the reader thread ("serial-reader PORT") only. {@link #write}
 * may be called from any thread; it fails while the link is down.
 */
public final class SerialByteSource implements ByteSource {
    // VTIME has 100 ms resolution: the reader wakes at least this often to notice close().
    private static final int READ_TIMEOUT_MS = 100;
    // A write that cannot drain in this long means nothing is reading the other end.
    private static final int WRITE_TIMEOUT_MS = 2000;
    // Idle reads between checks that the port's device node still exists (about 1 s).
    private static final int IDLE_READS_PER_CHECK = 10;
    // Linux errnos jSerialComm reports from open()/flock().
    private static final int ENOENT = 2;
    private static final int EACCES = 13;
    private static final int EPERM = 1;
    private static final int EAGAIN = 11;
    private static final int EBUSY = 16;

    private final String portName;
    private final int baud;
    private final ReconnectPolicy reconnect;
    private final Clock clock;
    private final Object writeLock = new Object();

    private volatile SerialPort port;
    private volatile boolean closed;
    private Thread reader;

    public SerialByteSource(String portName, int baud) {
        this(portName, baud, ReconnectPolicy.DEFAULT, Clock.systemUTC());
    }

    public SerialByteSource(String portName, int baud, ReconnectPolicy reconnect, Clock clock) {
        if (baud <= 0) {
            throw new IllegalArgumentException("baud rate must be positive, not " + baud);
        }
        this.portName = portName;
        this.baud = baud;
        this.reconnect = reconnect;
        this.clock = clock;
    }

    @Override
    public String describe() {
        return "serial@" + portName + ":" + baud;
    }

    public String portName() {
        return portName;
    }

    public int baud() {
        return baud;
    }

    /** Whether the port is open right now. */
    public boolean isConnected() {
        return port != null;
    }

    @Override
    public synchronized void start(ByteSink sink) throws IOException {
        if (reader != null) {
            throw new IllegalStateException(describe() + " already started");
        }
        if (closed) {
            throw new IOException(describe() + " is closed");
        }
        port = open();
        reader = new Thread(() -> run(sink), "serial-reader " + portName);
        reader.setDaemon(true);
        reader.start();
    }

    @Override
    public void write(byte[] data) throws IOException {
        synchronized (writeLock) {
            SerialPort p = port;
            if (p == null) {
                throw new IOException(describe() + ": not connected (waiting for the port to come back)");
            }
            int off = 0;
            while (off < data.length) {
                int n = p.writeBytes(data, data.length - off, off);
                if (n <= 0) {
                    throw new IOException(describe() + ": write failed"
                            + (n == 0 ? " (nothing drained the port for " + WRITE_TIMEOUT_MS + " ms)"
                            : " (error " + p.getLastErrorCode() + ")"));
                }
                off += n;
            }
        }
    }

    @Override
    public void close() {
        Thread r;
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
            r = reader;
        }
        SerialPort p = port;
        if (p != null) {
            p.closePort();
        }
        if (r != null && r != Thread.currentThread()) {
            r.interrupt();
            try {
                r.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    private void run(ByteSink sink) {
        sink.onStatus(status(State.CONNECTED, describe() + ": connected"));
        byte[] buf = new byte[4096];
        int idle = 0;
        while (!closed) {
            SerialPort p = port;
            int n = p.readBytes(buf, buf.length);
            if (closed) {
                break;
            }
            if (n > 0) {
                idle = 0;
                sink.onBytes(buf, 0, n, Micros.now(clock));
                continue;
            }
            String lost = null;
            if (n < 0) {
                lost = "read error " + p.getLastErrorCode();
            } else if (++idle % IDLE_READS_PER_CHECK == 0 && isPath() && !Files.exists(Path.of(portName))) {
                lost = portName + " disappeared";
            }
            if (lost != null) {
                port = null;
                p.closePort();
                sink.onStatus(status(State.RECONNECTING, describe() + ": port lost (" + lost + "), reconnecting"));
                if (!reconnect(sink)) {
                    break;
                }
                idle = 0;
            }
        }
        SerialPort p = port;
        port = null;
        if (p != null) {
            p.closePort();
        }
        sink.onStatus(status(State.DISCONNECTED, describe() + ": closed"));
    }

    // Returns true once the port is back, false when closed meanwhile.
    private boolean reconnect(ByteSink sink) {
        long since = System.nanoTime();
        String lastError = null;
        for (int attempt = 0; !closed; attempt++) {
            try {
                Thread.sleep(reconnect.delay(attempt).toMillis());
            } catch (InterruptedException e) {
                if (closed) {
                    return false;
                }
            }
            if (closed) {
                return false;
            }
            try {
                SerialPort p = open();
                synchronized (this) {
                    if (closed) {
                        p.closePort();
                        return false;
                    }
                    port = p;
                }
                long ms = (System.nanoTime() - since) / 1_000_000;
                sink.onStatus(status(State.CONNECTED, describe() + ": reconnected after "
                        + String.format("%.1f", ms / 1000.0) + " s"));
                return true;
            } catch (IOException e) {
                if (!e.getMessage().equals(lastError)) {
                    lastError = e.getMessage();
                    sink.onStatus(status(State.RECONNECTING, lastError + "; retrying"));
                }
            }
        }
        return false;
    }

    private SerialPort open() throws IOException {
        if (isPath() && !Files.exists(Path.of(portName))) {
            throw missing();
        }
        SerialPort p;
        try {
            p = SerialPort.getCommPort(portName);
        } catch (SerialPortInvalidPortException e) {
            throw missing();
        }
        p.setComPortParameters(baud, 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        p.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        p.setComPortTimeouts(SerialPort.TIMEOUT_READ_SEMI_BLOCKING | SerialPort.TIMEOUT_WRITE_BLOCKING,
                READ_TIMEOUT_MS, WRITE_TIMEOUT_MS);
        if (p.openPort()) {
            return p;
        }
        int err = p.getLastErrorCode();
        String what = switch (err) {
            case EAGAIN, EBUSY -> "port " + portName + " is busy: another program has it open"
                    + " (a SerialForwarder, a terminal, ModemManager?)";
            case EACCES, EPERM -> "permission denied on " + portName
                    + " (on Linux add yourself to the 'dialout' group and log in again)";
            // jSerialComm reports 2 both for ENOENT and for "already open in this process".
            case ENOENT -> isPath() && !Files.exists(Path.of(portName)) ? null
                    : "port " + portName + " is busy: it is already open in this program";
            default -> "cannot open port " + portName + " (error " + err + ")";
        };
        if (what == null) {
            throw missing();
        }
        throw new IOException(describe() + ": " + what);
    }

    private IOException missing() {
        String present = SerialPorts.list().stream().map(SerialPorts.PortInfo::path).collect(Collectors.joining(", "));
        return new IOException(describe() + ": port " + portName + " does not exist"
                + (present.isEmpty() ? " (no serial ports found)" : " (ports present: " + present + ")"));
    }

    private boolean isPath() {
        return portName.indexOf('/') >= 0;
    }

    private SourceStatus status(State s, String msg) {
        return new SourceStatus(s, msg, Micros.now(clock));
    }
}
