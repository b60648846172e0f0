package org.netconsole.app.model;

import java.util.AbstractList;
import java.util.Arrays;
import java.util.List;
import java.util.RandomAccess;

/**
 * A list that only grows, written by one thread, whose {@link #view() views} are immutable:
 * items live in fixed-size chunks that are never moved, so a view is just (chunks, size) and
 * costs O(1) to take however long the log gets (a 2-hour session's packets).
 */
final class AppendOnlyLog<T> {
    private static final int SHIFT = 12;
    private static final int CHUNK = 1 << SHIFT;

    private Object[][] chunks = new Object[16][];
    private int size;

    void add(T item) {
        int c = size >>> SHIFT;
        if (c == chunks.length) {
            chunks = Arrays.copyOf(chunks, c * 2); // old views keep the old spine; the chunks are shared
        }
        if (chunks[c] == null) {
            chunks[c] = new Object[CHUNK];
        }
        chunks[c][size & (CHUNK - 1)] = item;
        size++;
    }

    int size() {
        return size;
    }

    void clear() {
        chunks = new Object[16][];
        size = 0;
    }

    /** An unmodifiable list of the items added so far; later additions do not show in it. */
    List<T> view() {
        return new View<>(chunks, size);
    }

    private static final class View<T> extends AbstractList<T> implements RandomAccess {
        private final Object[][] chunks;
        private final int size;

        View(Object[][] chunks, int size) {
            this.chunks = chunks;
            this.size = size;
        }

        @Override
        @SuppressWarnings("unchecked")
        public T get(int index) {
            if (index < 0 || index >= size) {
                throw new IndexOutOfBoundsException(index + " of " + size);
            }
            return (T) chunks[index >>> SHIFT][index & (CHUNK - 1)];
        }

        @Override
        public int size() {
            return size;
        }
    }
}
