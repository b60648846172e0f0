package org.netconsole.link.record;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Path;

/**
 * A fault-injecting disk for {@link SessionRecorder}: the recorder's real files, but writes beyond
 * the free space write what fits and then fail with ENOSPC's message, as write(2) does on a full
 * filesystem; cutting a file back frees what it cut.
 */
final class FullDisk implements SessionRecorder.Opener {
    private long free = Long.MAX_VALUE;

    synchronized void setFree(long bytes) {
        free = bytes;
    }

    @Override
    public SessionRecorder.RecordFile open(Path file) throws IOException {
        SessionRecorder.RecordFile real = SessionRecorder.openChannel(file);
        return new SessionRecorder.RecordFile() {
            @Override
            public void writeFully(ByteBuffer b) throws IOException {
                synchronized (FullDisk.this) {
                    if (b.remaining() > free) {
                        real.writeFully(b.slice(b.position(), (int) free));
                        free = 0;
                        throw new IOException("No space left on device");
                    }
                    free -= b.remaining();
                    real.writeFully(b);
                }
            }

            @Override
            public long size() throws IOException {
                return real.size();
            }

            @Override
            public void truncate(long size) throws IOException {
                synchronized (FullDisk.this) {
                    long cut = real.size() - size;
                    real.truncate(size);
                    if (free != Long.MAX_VALUE && cut > 0) {
                        free += cut;
                    }
                }
            }

            @Override
            public void force() throws IOException {
                real.force();
            }

            @Override
            public void close() throws IOException {
                real.close();
            }
        };
    }
}
