package io.github.cnl.experiment;

import io.github.cnl.persist.AtomicFile;
import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * A study's rows file ({@code episodes.csv}, {@code compare.csv}): the header line
 * ({@link Schema#headerLine()}), then one line per finished episode, each ended by {@code \n}.
 *
 * <p>While a plan runs, rows are appended as whole lines, each in one write, so that a killed run
 * leaves at most one unterminated line, at the end: {@link #read} reports it as a torn last row
 * and {@link #openAppender} cuts it off before appending. A malformed line anywhere else is damage
 * that no interruption explains: it is refused with its line number. At the end
 * {@link #finalise} rewrites the file sorted by cell then episode through a temporary file and an
 * atomic rename, so that a reader never sees it half written.
 */
final class RowsCsv {

    private RowsCsv() {
    }

    /**
     * What a file holds.
     *
     * @param rows the complete rows, sorted by key, one per key
     * @param completeLength the byte length of the header and the complete lines, 0 when not even
     *        the header is complete
     * @param tornLine the line number (from 1) of an unterminated last line, 0 if there is none
     */
    record Contents(List<Row> rows, long completeLength, int tornLine) {

        /**
         * Copies the rows.
         *
         * @param rows the complete rows, sorted by key, one per key
         * @param completeLength the byte length of the header and the complete lines
         * @param tornLine the line number (from 1) of an unterminated last line, 0 if there is none
         */
        public Contents {
            rows = List.copyOf(rows);
        }

        /** An absent or empty file. */
        public static final Contents EMPTY = new Contents(List.of(), 0, 0);
    }

    /**
     * Reads a file, keeping its complete lines, each checked against the plan.
     *
     * @param file the file; absent means empty
     * @param plan the plan its rows must belong to (cells in the grid, seeds of the seed plan)
     * @return its rows
     * @throws IOException if the file cannot be read
     * @throws IllegalArgumentException naming the file and line if the header is not the schema's, a
     *         complete line is malformed or not of the plan, or two lines hold the same episode
     *         with different outcomes
     */
    public static Contents read(Path file, Plan plan) throws IOException {
        if (!Files.exists(file)) {
            return Contents.EMPTY;
        }
        byte[] bytes = Files.readAllBytes(file);
        int lastNewline = lastIndexOf(bytes, (byte) '\n');
        int complete = 0;
        String[] lines = new String[0];
        if (lastNewline >= 0) {
            lines = new String(bytes, 0, lastNewline, StandardCharsets.UTF_8).split("\n", -1);
            complete = lines.length;
        }
        int torn = lastNewline + 1 < bytes.length ? complete + 1 : 0;
        if (complete == 0) {
            return new Contents(List.of(), 0, torn);
        }
        String header = plan.schema().headerLine();
        if (!lines[0].equals(header)) {
            throw new IllegalArgumentException(file + " is not a " + plan.schema().name()
                    + " rows file: its first line is not the header " + header);
        }
        Map<EpisodeKey, Row> rows = new TreeMap<>();
        for (int n = 1; n < lines.length; n++) {
            Row row;
            try {
                row = plan.parseRow(lines[n]);
                plan.checkMember(row);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(file + " line " + (n + 1) + " is damaged or not of this plan: "
                        + e.getMessage(), e);
            }
            Row earlier = rows.putIfAbsent(row.key(), row);
            if (earlier != null && !earlier.sameOutcome(row)) {
                throw new IllegalArgumentException(file + " line " + (n + 1) + " holds " + row.key()
                        + " again with another outcome (" + earlier.difference(row) + ")");
            }
        }
        return new Contents(new ArrayList<>(rows.values()), lastNewline + 1L, torn);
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
     * Opens a file to append rows after what {@link #read} found in it: cuts off any torn last
     * line, and writes the header if the file held no complete header.
     *
     * @param file the file (created if absent; never followed if it is a symbolic link)
     * @param schema the schema of its rows
     * @param existing what {@link #read} returned for it
     * @return the appender; close it before {@link #finalise}
     * @throws IOException if the file cannot be opened or written
     */
    public static Appender openAppender(Path file, Schema schema, Contents existing) throws IOException {
        FileChannel channel = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.WRITE,
                LinkOption.NOFOLLOW_LINKS);
        try {
            channel.truncate(existing.completeLength());
            channel.position(existing.completeLength());
            Appender appender = new Appender(channel);
            if (existing.completeLength() == 0) {
                appender.writeLine(schema.headerLine());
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
     * @param schema the schema of its rows
     * @param rows the rows, one per key
     * @throws IOException if the file cannot be written
     * @throws IllegalArgumentException if two rows have the same key
     */
    public static void finalise(Path file, Schema schema, Collection<Row> rows) throws IOException {
        StringBuilder text = new StringBuilder(schema.headerLine()).append('\n');
        for (Row row : sorted(rows)) {
            text.append(row.toCsvLine()).append('\n');
        }
        AtomicFile.writeString(file, text.toString());
    }

    /**
     * @param rows rows, one per key
     * @return them sorted by cell then episode
     * @throws IllegalArgumentException if two rows have the same key
     */
    public static List<Row> sorted(Collection<Row> rows) {
        Map<EpisodeKey, Row> sorted = new TreeMap<>();
        for (Row row : rows) {
            if (sorted.put(row.key(), row) != null) {
                throw new IllegalArgumentException("two rows hold " + row.key());
            }
        }
        return List.copyOf(sorted.values());
    }

    /** Appends rows to an open file, one whole line per write; safe to call from several threads. */
    static final class Appender implements Closeable {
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
        public synchronized void append(Row row) throws IOException {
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
