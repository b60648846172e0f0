package org.netconsole.app;

import java.io.FileInputStream;
import java.io.IOException;
import java.io.RandomAccessFile;
import java.lang.reflect.Field;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;

/**
 * {@code -XX:TieredStopAtLevel=1} set in the running JVM, which a jar cannot pass. The compiler directive ({@link
 * QuickCompilation}) keeps C2 out but not C1's profiling tier: HotSpot's tiered policy still compiles each warm method
 * with full profiling first (tier 3), and when C2 refuses it, once more without (tier 1); measured on the 24-hour
 * capture's {@code process}, that flag takes a fifth of the run's CPU off (docs/PERFORMANCE.md, branches c1jit,
 * speed23). HotSpot reads the flag at every compile decision (CompilationPolicy::highest_compile_level), so it holds
 * from the next compile on.
 *
 * <p>How: the flag's storage is found the way HotSpot's own Serviceability Agent finds it, through the tables the JVM
 * exports for it ({@code gHotSpotVMStructs}, {@code gHotSpotVMTypes}: symbols of libjvm.so, read from its ELF dynamic
 * symbol table and the address /proc/self/maps gives it): {@code JVMFlag::flags}, each flag's name and address. It is
 * written only when every step checks out (a 64-bit Linux HotSpot that names the flag, holding its default 4);
 * otherwise nothing is written and the caller falls back to the directive. No state of its own.
 */
final class QuickTier {
    private static final String FLAG = "TieredStopAtLevel";
    private static final long DEFAULT_LEVEL = 4;
    private static final List<String> SYMBOLS = List.of(
            "gHotSpotVMStructs",
            "gHotSpotVMStructEntryArrayStride",
            "gHotSpotVMStructEntryTypeNameOffset",
            "gHotSpotVMStructEntryFieldNameOffset",
            "gHotSpotVMStructEntryIsStaticOffset",
            "gHotSpotVMStructEntryOffsetOffset",
            "gHotSpotVMStructEntryAddressOffset",
            "gHotSpotVMTypes",
            "gHotSpotVMTypeEntryArrayStride",
            "gHotSpotVMTypeEntryTypeNameOffset",
            "gHotSpotVMTypeEntrySizeOffset");

    /** {@code java -Dnetconsole.quickTier=false -jar ...} leaves the JVM's flag alone (the directive still applies). */
    static final String OFF_SWITCH = "netconsole.quickTier";

    private QuickTier() {}

    /** @return true when the flag now reads 1 (set here); false when anything did not check out (nothing written) */
    static boolean request() {
        if ("false".equals(System.getProperty(OFF_SWITCH))) {
            return false; // an operator who distrusts the write into the JVM's memory: only slower
        }
        try {
            if (!"amd64".equals(System.getProperty("os.arch")) && !"aarch64".equals(System.getProperty("os.arch"))) {
                return false;
            }
            Memory m = Memory.open();
            if (m == null) {
                return false;
            }
            Library jvm = Library.find();
            if (jvm == null) {
                return false;
            }
            long[] sym = jvm.symbols(SYMBOLS);
            if (sym == null) {
                return false;
            }
            return m.setTieredStop(jvm.base, sym);
        } catch (Exception | LinkageError e) { // another JVM, another layout, no /proc: only slower
            return false;
        }
    }

    /** libjvm.so as this process maps it: its file and load address. */
    private static final class Library {
        final Path file;
        final long base;

        private Library(Path file, long base) {
            this.file = file;
            this.base = base;
        }

        /**
         * From /proc/self/maps, the mapping of libjvm.so's first byte: its start is the load address. Its bytes read
         * by hand: the lines and regular expressions of java.nio.file and java.util.regex would load for tens of ms.
         */
        static Library find() throws IOException {
            byte[] maps;
            try (FileInputStream in = new FileInputStream("/proc/self/maps")) {
                maps = in.readAllBytes();
            }
            int from = 0;
            for (int i = 0; i < maps.length; i++) {
                if (maps[i] != '\n') {
                    continue;
                }
                // start-end perms offset dev inode path
                String line = new String(maps, from, i - from, StandardCharsets.US_ASCII);
                from = i + 1;
                if (!line.endsWith("/libjvm.so")) {
                    continue;
                }
                int dash = line.indexOf('-');
                int perms = line.indexOf(' ');
                int offset = line.indexOf(' ', perms + 1);
                int offsetEnd = line.indexOf(' ', offset + 1);
                int path = line.indexOf('/');
                if (dash < 0 || perms < dash || offset < 0 || offsetEnd < 0 || path < offsetEnd) {
                    return null;
                }
                if (Long.parseLong(line.substring(offset + 1, offsetEnd), 16) == 0) {
                    return new Library(
                            Path.of(line.substring(path)), Long.parseUnsignedLong(line.substring(0, dash), 16));
                }
            }
            return null;
        }

        /**
         * The load-relative values of {@code names} in the ELF's dynamic symbol table (null when one is missing or the
         * file is not a 64-bit little-endian shared object whose first segment loads at 0), the scan ending once all
         * are found. Read with java.io: NIO's channels would initialise for milliseconds on this thread.
         */
        long[] symbols(List<String> names) throws IOException {
            try (RandomAccessFile f = new RandomAccessFile(file.toFile(), "r")) {
                Bytes h = Bytes.read(f, 0, 64);
                if (h.i32(0) != 0x464C457F || h.b[4] != 2 || h.b[5] != 1 || h.i16(16) != 3) {
                    return null; // not ELF, not 64-bit, not little-endian, not ET_DYN
                }
                if (!firstLoadAtZero(f, h)) {
                    return null;
                }
                long shoff = h.i64(0x28);
                int shentsize = h.i16(0x3A);
                int shnum = h.i16(0x3C);
                Bytes sh = Bytes.read(f, shoff, shentsize * shnum);
                for (int i = 0; i < shnum; i++) {
                    int s = i * shentsize;
                    if (sh.i32(s + 4) != 11) { // SHT_DYNSYM
                        continue;
                    }
                    int link = sh.i32(s + 0x28) * shentsize;
                    Bytes syms = Bytes.read(f, sh.i64(s + 0x18), (int) sh.i64(s + 0x20));
                    Bytes strs = Bytes.read(f, sh.i64(link + 0x18), (int) sh.i64(link + 0x20));
                    return lookUp(syms, (int) sh.i64(s + 0x38), strs, names);
                }
                return null;
            }
        }

        private static boolean firstLoadAtZero(RandomAccessFile f, Bytes h) throws IOException {
            int phentsize = h.i16(0x36);
            int phnum = h.i16(0x38);
            Bytes ph = Bytes.read(f, h.i64(0x20), phentsize * phnum);
            for (int i = 0; i < phnum; i++) {
                if (ph.i32(i * phentsize) == 1) { // PT_LOAD
                    return ph.i64(i * phentsize + 0x10) == 0 && ph.i64(i * phentsize + 0x08) == 0;
                }
            }
            return false;
        }

        private static long[] lookUp(Bytes syms, int entry, Bytes strs, List<String> names) {
            byte[][] wanted = new byte[names.size()][];
            for (int k = 0; k < wanted.length; k++) {
                wanted[k] = names.get(k).getBytes(StandardCharsets.US_ASCII);
            }
            long[] value = new long[wanted.length];
            int found = 0;
            for (int at = 0; entry > 0 && at + entry <= syms.b.length && found < wanted.length; at += entry) {
                int name = syms.i32(at);
                // every wanted name starts "gHotSpotVM": most symbols differ at their first byte
                if (name <= 0 || name >= strs.b.length || strs.b[name] != 'g') {
                    continue;
                }
                for (int k = 0; k < wanted.length; k++) {
                    if (value[k] == 0 && named(strs.b, name, wanted[k])) {
                        value[k] = syms.i64(at + 8);
                        found++;
                        break;
                    }
                }
            }
            return found == wanted.length ? value : null;
        }

        private static boolean named(byte[] strs, int at, byte[] name) {
            if (at + name.length >= strs.length) {
                return false;
            }
            for (int i = 0; i < name.length; i++) {
                if (strs[at + i] != name[i]) {
                    return false;
                }
            }
            return strs[at + name.length] == 0;
        }
    }

    /** Bytes of the ELF file, read as little-endian numbers. */
    private static final class Bytes {
        final byte[] b;

        private Bytes(byte[] b) {
            this.b = b;
        }

        static Bytes read(RandomAccessFile f, long at, int n) throws IOException {
            if (at < 0 || n < 0 || n > 1 << 24) {
                throw new IOException("not an ELF file this reads");
            }
            byte[] b = new byte[n];
            f.seek(at);
            f.readFully(b);
            return new Bytes(b);
        }

        int i16(int at) {
            return (b[at] & 0xFF) | (b[at + 1] & 0xFF) << 8;
        }

        int i32(int at) {
            return i16(at) | i16(at + 2) << 16;
        }

        long i64(int at) {
            return (i32(at) & 0xFFFFFFFFL) | (long) i32(at + 4) << 32;
        }
    }

    /** This process's memory through sun.misc.Unsafe: reads of the JVM's tables, one write. */
    private static final class Memory {
        private final sun.misc.Unsafe u;

        private Memory(sun.misc.Unsafe u) {
            this.u = u;
        }

        static Memory open() throws ReflectiveOperationException {
            Field f = sun.misc.Unsafe.class.getDeclaredField("theUnsafe");
            f.setAccessible(true);
            return new Memory((sun.misc.Unsafe) f.get(null));
        }

        /** Follows the exported tables to the flag and sets it to 1: whether it was found, checked and written. */
        boolean setTieredStop(long base, long[] sym) {
            long structs = u.getLong(base + sym[0]);
            long stride = u.getLong(base + sym[1]);
            long typeName = u.getLong(base + sym[2]);
            long fieldName = u.getLong(base + sym[3]);
            long isStatic = u.getLong(base + sym[4]);
            long offset = u.getLong(base + sym[5]);
            long address = u.getLong(base + sym[6]);
            if (structs == 0 || stride < 16 || stride > 256) {
                return false;
            }
            long flags = 0;
            long count = 0;
            long nameAt = -1;
            long addrAt = -1;
            for (long e = structs; ; e += stride) {
                long type = u.getLong(e + typeName);
                if (type == 0) {
                    break; // the table's end
                }
                if (!is(type, "JVMFlag")) {
                    continue;
                }
                long field = u.getLong(e + fieldName);
                boolean stat = u.getInt(e + isStatic) != 0;
                if (stat && is(field, "flags")) {
                    flags = u.getLong(u.getLong(e + address));
                } else if (stat && is(field, "numFlags")) {
                    count = u.getLong(u.getLong(e + address));
                } else if (!stat && is(field, "_name")) {
                    nameAt = u.getLong(e + offset);
                } else if (!stat && is(field, "_addr")) {
                    addrAt = u.getLong(e + offset);
                }
            }
            long size = typeSize(base, sym, "JVMFlag");
            if (flags == 0 || count <= 0 || count > 10_000 || size < 16 || nameAt < 0 || addrAt < 0) {
                return false;
            }
            if (nameAt + 8 > size || addrAt + 8 > size) {
                return false;
            }
            for (long i = 0; i < count; i++) {
                long flag = flags + i * size;
                long name = u.getLong(flag + nameAt);
                if (name != 0 && is(name, FLAG)) {
                    long value = u.getLong(flag + addrAt);
                    if (value == 0 || u.getLong(value) != DEFAULT_LEVEL) {
                        return false; // set on the command line, or not the flag this expects
                    }
                    u.putLong(value, 1);
                    return u.getLong(value) == 1;
                }
            }
            return false;
        }

        private long typeSize(long base, long[] sym, String name) {
            long types = u.getLong(base + sym[7]);
            long stride = u.getLong(base + sym[8]);
            long typeName = u.getLong(base + sym[9]);
            long sizeAt = u.getLong(base + sym[10]);
            if (types == 0 || stride < 16 || stride > 256) {
                return -1;
            }
            for (long e = types; ; e += stride) {
                long type = u.getLong(e + typeName);
                if (type == 0) {
                    return -1;
                }
                if (is(type, name)) {
                    return u.getLong(e + sizeAt);
                }
            }
        }

        /** Whether the C string at {@code p} is {@code s} (ASCII). */
        private boolean is(long p, String s) {
            for (int i = 0; i < s.length(); i++) {
                if (u.getByte(p + i) != s.charAt(i)) {
                    return false;
                }
            }
            return u.getByte(p + s.length()) == 0;
        }
    }
}
