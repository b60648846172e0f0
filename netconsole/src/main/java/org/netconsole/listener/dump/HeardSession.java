package org.netconsole.listener.dump;

import java.util.SortedMap;
import java.util.function.Consumer;

/**
 * What the listener heard of one NavMote session, line by line in lineSeq order, without holding a
 * {@link HeardLine} object per line: each is made when asked for. Read it when no packet is arriving
 * (a finished recording) or through {@link DumpTracker#lines()} for a copy.
 */
public interface HeardSession {
    boolean isEmpty();

    /** The highest lineSeq heard, -1 when none. */
    long lastSeq();

    /** The line heard with this lineSeq, or null. */
    HeardLine get(long seq);

    /** The heard line with the highest lineSeq below {@code seq}, or null. */
    HeardLine before(long seq);

    /** The heard line with the lowest lineSeq above {@code seq}, or null. */
    HeardLine after(long seq);

    /** Every heard line, ascending. */
    void forEach(Consumer<HeardLine> each);

    /** A view of lines already made (tests, and the GUI's copies). */
    static HeardSession of(SortedMap<Long, HeardLine> lines) {
        return new HeardSession() {
            @Override
            public boolean isEmpty() {
                return lines.isEmpty();
            }

            @Override
            public long lastSeq() {
                return lines.isEmpty() ? -1 : lines.lastKey();
            }

            @Override
            public HeardLine get(long seq) {
                return lines.get(seq);
            }

            @Override
            public HeardLine before(long seq) {
                SortedMap<Long, HeardLine> h = lines.headMap(seq);
                return h.isEmpty() ? null : h.get(h.lastKey());
            }

            @Override
            public HeardLine after(long seq) {
                SortedMap<Long, HeardLine> t = lines.tailMap(seq + 1);
                return t.isEmpty() ? null : t.get(t.firstKey());
            }

            @Override
            public void forEach(Consumer<HeardLine> each) {
                lines.values().forEach(each);
            }
        };
    }
}
