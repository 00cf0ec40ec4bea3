package io.github.cnl.persist;

import io.github.cnl.core.ContextLearner;

import io.github.cnl.core.LearnerState;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;

/**
 * Saves and loads learners as learner files: pretty-printed JSON of format {@value #FORMAT},
 * version {@value #VERSION}, described in the {@linkplain io.github.cnl.persist package
 * documentation}. A file holds one learner, and may also carry what a task needs to answer from it
 * ({@link Contents}): a description of the task as string entries, other named learners and named
 * numeric tables, so that a saved model is one file. A file of another {@linkplain Contents#kind()
 * kind} holds a composite that another part of cnl saves with these parts (settings as string
 * entries, its learners by name); {@link #read} and {@link #load} refuse it, {@link #readContents}
 * gives it. A learner restored from a file continues
 * exactly as the saved one would have ({@link io.github.cnl.core.ContextLearner#fromState}).
 *
 * <pre>{@code
 * LearnerFile.write(learner.exportState(), Path.of("model.json"));
 * ContextLearner again = ContextLearner.fromState(LearnerFile.read(Path.of("model.json"), 3));
 * }</pre>
 *
 * <p>Writing is atomic ({@link AtomicFile}): the file is written to a temporary file in the same
 * directory, forced to the device and renamed over the target, so a failure or a crash during a
 * save leaves the previous save intact. A file carries the SHA-256 checksum of its content, and
 * reading refuses, with an {@link InvalidLearnerFileException} whose message names the file and the
 * problem, a file whose content does not match its checksum, that is truncated or not JSON, that is
 * not a learner file, that has a format version this cnl does not read, whose fields are missing,
 * mistyped, out of range or inconsistent, or whose learner has another number of perceptions than
 * expected. Version 1 and the arm sidecar, formats of cnl's development that were never released,
 * are refused as such.
 */
public final class LearnerFile {

    /** The value of the {@code "format"} field of a learner file. */
    public static final String FORMAT = "cnl-learner";
    /** The format version this cnl writes. */
    public static final int VERSION = 2;
    /** The kind of a file that holds a learner, alone or with what its task needs: the default. */
    public static final String LEARNER = "learner";

    private LearnerFile() {
    }

    /**
     * A numeric table carried by a learner file, such as the situations a model was trained on.
     *
     * @param columns the names of the columns, at least one, none empty or repeated
     * @param rows the rows, each of one value per column (a deep copy); any double, non-finite ones
     *     included
     */
    public record Table(List<String> columns, double[][] rows) {

        /**
         * Copies and checks the columns and rows.
         *
         * @param columns the names of the columns, at least one, none empty or repeated (copied)
         * @param rows the rows, each of one value per column (deep-copied)
         * @throws IllegalArgumentException if there is no column, a name is empty or repeated, or a
         *     row has not one value per column
         */
        public Table {
            columns = List.copyOf(notNull(columns, "columns"));
            notNull(rows, "rows");
            if (columns.isEmpty()) {
                throw new IllegalArgumentException("a table needs at least one column, got none");
            }
            Set<String> seen = new HashSet<>();
            for (String c : columns) {
                if (c.isEmpty()) {
                    throw new IllegalArgumentException("column names must not be empty, got " + columns);
                }
                if (!seen.add(c)) {
                    throw new IllegalArgumentException("column \"" + c + "\" is named twice in " + columns);
                }
            }
            double[][] copy = new double[rows.length][];
            for (int r = 0; r < rows.length; r++) {
                if (rows[r].length != columns.size()) {
                    throw new IllegalArgumentException("row " + r + " has " + rows[r].length + " values for "
                            + columns.size() + " columns");
                }
                copy[r] = rows[r].clone();
            }
            rows = copy;
        }

        /** {@return the rows (a deep copy)} */
        @Override
        public double[][] rows() {
            double[][] copy = new double[rows.length][];
            for (int r = 0; r < rows.length; r++) {
                copy[r] = rows[r].clone();
            }
            return copy;
        }

        /** {@return the number of rows} */
        public int rowCount() {
            return rows.length;
        }

        /**
         * {@return the value}
         *
         * @param row a row index in [0, rowCount())
         * @param column a column index in [0, columns().size())
         * @throws IndexOutOfBoundsException if an index is out of range
         */
        public double value(int row, int column) {
            Objects.checkIndex(row, rows.length);
            Objects.checkIndex(column, columns.size());
            return rows[row][column];
        }

        /**
         * {@return the column's values, one per row}
         *
         * @param name a column's name
         * @throws IllegalArgumentException if the table has no such column
         */
        public double[] column(String name) {
            int c = columns.indexOf(name);
            if (c < 0) {
                throw new IllegalArgumentException("no column \"" + name + "\"; the columns are " + columns);
            }
            double[] values = new double[rows.length];
            for (int r = 0; r < rows.length; r++) {
                values[r] = rows[r][c];
            }
            return values;
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof Table t && columns.equals(t.columns) && Arrays.deepEquals(rows, t.rows);
        }

        @Override
        public int hashCode() {
            return 31 * columns.hashCode() + Arrays.deepHashCode(rows);
        }

        @Override
        public String toString() {
            return "Table[columns=" + columns + ", rows=" + rows.length + "]";
        }
    }

    /**
     * Everything a learner file holds: what kind of content it is, its learner, and what a task
     * needs besides it. The maps are sorted by name, which is the order they are written in.
     *
     * @param kind what the file holds: {@value #LEARNER} (the default) for a learner, alone or with
     *     what its task needs; another name for a composite saved by another part of cnl (such as
     *     {@code reacher}), whose reader checks it; a non-empty word of lowercase letters, digits
     *     and '-'
     * @param learner the learner's state; required for kind {@value #LEARNER}, null when a file of
     *     another kind holds its learners by name only
     * @param task a description of the task as string entries, such as {@code task=planar} (empty
     *     if none)
     * @param settings settings of what the file holds as string entries, such as
     *     {@code reach.damping=3} (empty if none)
     * @param learners other learners by name, such as a forward model beside an inverse model (empty
     *     if none)
     * @param tables numeric tables by name, such as the training situations (empty if none)
     */
    public record Contents(String kind, LearnerState learner, Map<String, String> task, Map<String, String> settings,
            Map<String, LearnerState> learners, Map<String, Table> tables) {

        /**
         * Copies the maps, sorted by name and unmodifiable.
         *
         * @param kind what the file holds, {@value #LEARNER} for a learner
         * @param learner the learner's state (null only for a kind other than {@value #LEARNER})
         * @param task the task's entries (copied)
         * @param settings the settings' entries (copied)
         * @param learners other learners by name (copied)
         * @param tables numeric tables by name (copied)
         * @throws IllegalArgumentException if the kind is not a word of lowercase letters, digits and
         *     '-', a learner file of kind {@value #LEARNER} has no learner, a map, a name, a key or a
         *     value is null, or a name or key is empty
         */
        public Contents {
            notNull(kind, "kind");
            if (!kind.matches("[a-z0-9][a-z0-9-]*")) {
                throw new IllegalArgumentException("kind must be a word of lowercase letters, digits and '-', got \""
                        + kind + "\"");
            }
            if (kind.equals(LEARNER)) {
                notNull(learner, "learner");
            }
            task = sorted(task, "task");
            settings = sorted(settings, "settings");
            learners = sorted(learners, "learners");
            tables = sorted(tables, "tables");
        }

        /**
         * Contents of kind {@value #LEARNER}, without settings.
         *
         * @param learner the learner's state
         * @param task the task's entries (copied)
         * @param learners other learners by name (copied)
         * @param tables numeric tables by name (copied)
         * @throws IllegalArgumentException if anything is null, or a name or key is empty
         */
        public Contents(LearnerState learner, Map<String, String> task, Map<String, LearnerState> learners,
                Map<String, Table> tables) {
            this(LEARNER, learner, task, Map.of(), learners, tables);
        }

        /**
         * {@return contents of that learner alone}
         *
         * @param learner the learner's state
         */
        public static Contents of(LearnerState learner) {
            return new Contents(learner, Map.of(), Map.of(), Map.of());
        }

        /**
         * Checks that these contents are of a kind.
         *
         * @param file the file they were read from, for the message
         * @param expected the kind the caller reads
         * @param what what the caller reads, for the message, such as "an arm model"
         * @throws InvalidLearnerFileException with {@link InvalidLearnerFileException.Reason#WRONG_KIND}
         *     if they are of another kind; the message names the file, both kinds and {@code what}
         */
        public void requireKind(Path file, String expected, String what) throws InvalidLearnerFileException {
            notNull(file, "file");
            notNull(expected, "expected");
            notNull(what, "what");
            if (!kind.equals(expected)) {
                throw new InvalidLearnerFileException(InvalidLearnerFileException.Reason.WRONG_KIND, file
                        + " is a learner file of kind \"" + kind + "\", not " + what + " (kind \"" + expected + "\")",
                        null);
            }
        }

        private static <V> Map<String, V> sorted(Map<String, V> map, String what) {
            notNull(map, what);
            TreeMap<String, V> copy = new TreeMap<>();
            for (Map.Entry<String, V> e : map.entrySet()) {
                String name = notNull(e.getKey(), what + " name");
                if (name.isEmpty()) {
                    throw new IllegalArgumentException(what + " names must not be empty");
                }
                copy.put(name, notNull(e.getValue(), what + " \"" + name + "\""));
            }
            return Collections.unmodifiableSortedMap(copy);
        }
    }

    /**
     * Saves a learner, with a checksum of its content, atomically: a crash during the save leaves any
     * previous file intact. The same as {@code write(learner.exportState(), file)}.
     *
     * @param learner the learner
     * @param file the target file
     * @throws IOException if the file cannot be written
     */
    public static void save(ContextLearner learner, Path file) throws IOException {
        write(notNull(learner, "learner").exportState(), file);
    }

    /**
     * Loads a learner saved by {@link #save}; it continues exactly as the saved one would have. The
     * same as {@code ContextLearner.fromState(read(file))}.
     *
     * @param file the file
     * @return the learner
     * @throws IOException if the file cannot be read, or is truncated, corrupted, does not match its
     *     checksum, is of another version or not a cnl learner ({@link InvalidLearnerFileException}
     *     says which)
     */
    public static ContextLearner load(Path file) throws IOException {
        LearnerState state = read(file);
        try {
            return ContextLearner.fromState(state);
        } catch (IllegalArgumentException e) {
            throw new InvalidLearnerFileException(InvalidLearnerFileException.Reason.CORRUPTED,
                    file + " is corrupted: " + e.getMessage(), e);
        }
    }

    /**
     * Writes a learner's state alone, atomically replacing {@code file} if it exists.
     *
     * @param state the state, from {@link io.github.cnl.core.ContextLearner#exportState()}
     * @param file the file to write; its directory must exist
     * @throws IOException if the file cannot be written; the previous file is then unchanged
     */
    public static void write(LearnerState state, Path file) throws IOException {
        notNull(state, "state");
        write(Contents.of(state), file);
    }

    /**
     * Writes a learner with what its task needs, atomically replacing {@code file} if it exists.
     *
     * @param contents the learner, the task's entries, other learners and tables
     * @param file the file to write; its directory must exist
     * @throws IOException if the file cannot be written; the previous file is then unchanged
     */
    public static void write(Contents contents, Path file) throws IOException {
        notNull(contents, "contents");
        notNull(file, "file");
        AtomicFile.write(file, out -> LearnerFileWriter.write(contents, out));
    }

    /**
     * Reads everything a learner file holds.
     *
     * @param file a learner file
     * @return the learner and what the file carries besides it
     * @throws InvalidLearnerFileException if the file is refused; {@link InvalidLearnerFileException#reason()}
     *     and the message say why
     * @throws IOException if the file cannot be read
     */
    public static Contents readContents(Path file) throws IOException {
        notNull(file, "file");
        return decode(file, 0);
    }

    /**
     * Reads a learner's state, whatever its number of perceptions.
     *
     * @param file a learner file of kind {@value #LEARNER}
     * @return the state, for {@link io.github.cnl.core.ContextLearner#fromState}
     * @throws InvalidLearnerFileException if the file is refused; {@link InvalidLearnerFileException#reason()}
     *     and the message say why
     * @throws IOException if the file cannot be read
     */
    public static LearnerState read(Path file) throws IOException {
        notNull(file, "file");
        return learnerOf(file, decode(file, 0));
    }

    /**
     * Reads a learner's state and requires a number of perceptions.
     *
     * @param file a learner file of kind {@value #LEARNER}
     * @param expectedPerceptions the number of perceptions the learner must have, at least 1
     * @return the state, for {@link io.github.cnl.core.ContextLearner#fromState}
     * @throws InvalidLearnerFileException if the file is refused, in particular with
     *     {@link InvalidLearnerFileException.Reason#WRONG_PERCEPTIONS} and a message naming both
     *     numbers if the learner has another number of perceptions
     * @throws IOException if the file cannot be read
     * @throws IllegalArgumentException if {@code expectedPerceptions < 1}
     */
    public static LearnerState read(Path file, int expectedPerceptions) throws IOException {
        notNull(file, "file");
        if (expectedPerceptions < 1) {
            throw new IllegalArgumentException("expectedPerceptions must be >= 1, got " + expectedPerceptions);
        }
        return learnerOf(file, decode(file, expectedPerceptions));
    }

    private static LearnerState learnerOf(Path file, Contents contents) throws InvalidLearnerFileException {
        contents.requireKind(file, LEARNER, "a learner");
        return contents.learner();
    }

    private static Contents decode(Path file, int expectedPerceptions) throws IOException {
        try (InputStream in = open(file)) {
            return decode(in, file.toString(), expectedPerceptions);
        }
    }

    /**
     * @param in a learner file's bytes (not closed)
     * @param name the file's name, for messages
     * @param expectedPerceptions the number of perceptions required of the learner, or 0 for any
     * @return the contents
     * @throws IOException if the file is refused or cannot be read
     */
    static Contents decode(InputStream in, String name, int expectedPerceptions) throws IOException {
        return LearnerFileReader.read(JsonObject.root(JsonInput.parse(in, name), name, "a cnl learner file"),
                expectedPerceptions);
    }

    /**
     * Opens a file to read it whole; a directory is refused at once with its path (reading one
     * would fail with the system's bare "Is a directory").
     */
    private static InputStream open(Path file) throws IOException {
        if (Files.isDirectory(file)) {
            throw new FileSystemException(file.toString(), null, "is a directory, not a file");
        }
        return new BufferedInputStream(Files.newInputStream(file));
    }

    private static <T> T notNull(T value, String name) {
        if (value == null) {
            throw new IllegalArgumentException(name + " must not be null");
        }
        return value;
    }
}
