package org.netconsole.core.msg;

import java.util.List;

/** The fields of one layout ({@link MessageType}, {@link LineLayout}) in wire order. */
public final class Fields {
    private final Field[] fields;
    private final boolean narrowed;

    Fields(Field... fields) {
        this.fields = fields;
        boolean n = false;
        for (Field f : fields) {
            n |= f.narrowed();
        }
        this.narrowed = n;
    }

    public int count() {
        return fields.length;
    }

    /** Field {@code i}, without a list. */
    public Field get(int i) {
        return fields[i];
    }

    public List<Field> list() {
        return List.of(fields);
    }

    /** Field {@code i}'s value in the payload or line at {@code b[off]}. */
    int read(int i, byte[] b, int off) {
        return fields[i].readInt(b, off);
    }

    void check(int i, long v) {
        fields[i].check(v);
    }

    /** Checks {@code values} (one per field, in wire order): a record's constructor. */
    void checkAll(long... values) {
        for (int i = 0; i < values.length; i++) {
            fields[i].check(values[i]);
        }
    }

    /** The first field at {@code b[off]} outside the range the protocol gives it, or null. */
    String problem(byte[] b, int off) {
        if (narrowed) {
            for (Field f : fields) {
                String why = f.problem(f.read(b, off));
                if (why != null) {
                    return why;
                }
            }
        }
        return null;
    }
}
