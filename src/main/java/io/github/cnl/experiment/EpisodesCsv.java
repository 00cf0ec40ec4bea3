package io.github.cnl.experiment;

import io.github.cnl.persist.AtomicFile;
import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The file {@code episodes.csv}: one header line ({@link EpisodeRow#HEADER}), then one line per
 * finished experience, each ended by {@code \n}.
 *
 * <p>While a sweep runs, rows are appended as whole lines, each written at once, so that an
 * interrupted sweep leaves at most one unterminated line at the end; {@link #read(Path)} ignores such
 * a line and {@link #openAppender(Path, Contents)} cuts it off before appending. At the end,
 * {@link #finalise(Path, Collection)} rewrites the file sorted by cell then episode through a
 * temporary file and an atomic rename, so that a reader never sees it half written.
 */
public final class EpisodesCsv {

    /** The file's name in an output directory. */
    public static final String FILE_NAME = "episodes.csv";

    private EpisodesCsv() {
    }

    /**
     * What a file holds.
     *
     * @param rows the complete rows, sorted by key, one per key
     * @param completeLength the byte length of the header and the complete lines, 0 when not even
     *        the header is complete
     * @param partialTail whether an unterminated line follows them
     */
    public record Contents(List<EpisodeRow> rows, long completeLength, boolean partialTail) {

        /**
         * Copies the rows.
         *
         * @param rows the complete rows, sorted by key, one per key
         * @param completeLength the byte length of the header and the complete lines, 0 when not even
         *        the header is complete
         * @param partialTail whether an unterminated line follows them
         */
        public Contents {
            rows = List.copyOf(rows);
        }

        /** An absent or empty file. */
        public static final Contents EMPTY = new Contents(List.of(), 0, false);
    }

    /**
     * Reads a file, keeping its complete lines.
     *
     * @param file the file; absent means empty
     * @return its rows
     * @throws IOException if the file cannot be read
     * @throws IllegalArgumentException if the header is not {@link EpisodeRow#HEADER}, a complete line is
     *         malformed, or two lines hold the same experience with different outcomes
     */
    public static Contents read(Path file) throws IOException {
        if (!Files.exists(file)) {
            return Contents.EMPTY;
        }
        byte[] bytes = Files.readAllBytes(file);
        int lastNewline = lastIndexOf(bytes, (byte) '\n');
        if (lastNewline < 0) {
            return new Contents(List.of(), 0, bytes.length > 0);
        }
        String text = new String(bytes, 0, lastNewline, StandardCharsets.UTF_8);
        String[] lines = text.split("\r?\n", -1);
        if (!lines[0].equals(EpisodeRow.HEADER)) {
            throw new IllegalArgumentException(file + " is not an episodes file: its first line is not the header "
                    + EpisodeRow.HEADER);
        }
        Map<ExperienceKey, EpisodeRow> rows = new TreeMap<>();
        for (int n = 1; n < lines.length; n++) {
            EpisodeRow row;
            try {
                row = EpisodeRow.parse(lines[n]);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(file + " line " + (n + 1) + ": " + e.getMessage(), e);
            }
            EpisodeRow earlier = rows.putIfAbsent(row.key(), row);
            if (earlier != null && !earlier.sameOutcome(row)) {
                throw new IllegalArgumentException(file + " line " + (n + 1) + " holds " + row.key()
                        + " again with another outcome");
            }
        }
        return new Contents(new ArrayList<>(rows.values()), lastNewline + 1L, lastNewline + 1 < bytes.length);
    }

    private static int lastIndexOf(byte[] bytes, byte b) {
        for (int i = bytes.length - 1; i >= 0; i--) {
            if (bytes[i] == b) {
                return i;
            }
        }
        return -1;
    }

    /**
     * Opens a file to append rows after what {@link #read(Path)} found in it: cuts off any unterminated
     * last line, and writes the header if the file held no complete header.
     *
     * @param file the file (created if absent)
     * @param existing what {@link #read(Path)} returned for it
     * @return the appender; close it before {@link #finalise(Path, Collection)}
     * @throws IOException if the file cannot be opened or written
     */
    public static Appender openAppender(Path file, Contents existing) throws IOException {
        FileChannel channel = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.WRITE);
        try {
            channel.truncate(existing.completeLength());
            channel.position(existing.completeLength());
            Appender appender = new Appender(channel);
            if (existing.completeLength() == 0) {
                appender.writeLine(EpisodeRow.HEADER);
            }
            return appender;
        } catch (IOException | RuntimeException e) {
            channel.close();
            throw e;
        }
    }

    /**
     * Rewrites a file with the given rows sorted by cell then episode, through a temporary file in the
     * same directory renamed over it at once.
     *
     * @param file the file
     * @param rows the rows, one per key
     * @throws IOException if the file cannot be written
     * @throws IllegalArgumentException if two rows have the same key
     */
    public static void finalise(Path file, Collection<EpisodeRow> rows) throws IOException {
        Map<ExperienceKey, EpisodeRow> sorted = new TreeMap<>();
        for (EpisodeRow row : rows) {
            if (sorted.put(row.key(), row) != null) {
                throw new IllegalArgumentException("two rows hold " + row.key());
            }
        }
        StringBuilder text = new StringBuilder(EpisodeRow.HEADER).append('\n');
        for (EpisodeRow row : sorted.values()) {
            text.append(row.toCsvLine()).append('\n');
        }
        AtomicFile.writeString(file, text.toString());
    }

    /** Appends rows to an open file, one whole line per write; safe to call from several threads. */
    public static final class Appender implements Closeable {
        private final FileChannel channel;

        private Appender(FileChannel channel) {
            this.channel = channel;
        }

        /**
         * Appends one row as one line and hands it to the operating system at once.
         *
         * @param row the row
         * @throws IOException if it cannot be written
         */
        public synchronized void append(EpisodeRow row) throws IOException {
            writeLine(row.toCsvLine());
        }

        private void writeLine(String line) throws IOException {
            ByteBuffer buffer = ByteBuffer.wrap((line + "\n").getBytes(StandardCharsets.UTF_8));
            while (buffer.hasRemaining()) {
                channel.write(buffer);
            }
        }

        /** Closes the file. */
        @Override
        public synchronized void close() throws IOException {
            channel.close();
        }
    }
}
