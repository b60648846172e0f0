package org.netconsole.app.report;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import org.netconsole.core.reassembly.SessionLines;

/** SHA-256 digests that name what a report was made from. */
public final class Digests {
    private Digests() {}

    /** The SHA-256 of a file's bytes, in lower-case hex (as {@code sha256sum} prints it). */
    public static String sha256(Path file) throws IOException {
        MessageDigest md = sha256();
        try (InputStream in = Files.newInputStream(file)) {
            byte[] buf = new byte[1 << 16];
            for (int n; (n = in.read(buf)) > 0; ) {
                md.update(buf, 0, n);
            }
        }
        return HexFormat.of().formatHex(md.digest());
    }

    /**
     * The SHA-256 of a session's lines: for each line in lineSeq order, its unwrapped lineSeq (8 bytes, big
     * endian) and its 16 bytes. The same data gives the same digest from a raw capture, a dump or live.
     */
    public static String lines(SessionLines s) {
        MessageDigest md = sha256();
        byte[] seq = new byte[8];
        for (int i = 0; i < s.size(); i++) {
            long v = s.seq()[i];
            for (int b = 0; b < 8; b++) {
                seq[b] = (byte) (v >>> (56 - 8 * b));
            }
            md.update(seq);
            md.update(s.lines().get(i).encode());
        }
        return HexFormat.of().formatHex(md.digest());
    }

    private static MessageDigest sha256() {
        try {
            return MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
    }
}
