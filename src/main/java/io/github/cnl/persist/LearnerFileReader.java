package io.github.cnl.persist;

import io.github.cnl.core.LearnerState;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads the root object of a learner file into {@link LearnerFile.Contents}, checking in this
 * order: the format name, the version, the checksum, the kind, the learner (required for kind
 * {@value LearnerFile#LEARNER}), the task's entries, the settings' entries, the other learners, the
 * tables, and that no other field is present.
 */
final class LearnerFileReader {

    private LearnerFileReader() {
    }

    /**
     * @param root the root object
     * @param expectedPerceptions the number of perceptions required of the learner, or 0 for any
     * @return the contents
     * @throws InvalidLearnerFileException if the file is refused; the message says why
     */
    static LearnerFile.Contents read(JsonObject root, int expectedPerceptions) throws InvalidLearnerFileException {
        LearnerJsonDecoder.checkFormat(root, LearnerFile.FORMAT, LearnerFile.VERSION);
        JsonChecksum.verify(root);
        String kind = root.has("kind") ? root.string("kind") : LearnerFile.LEARNER;
        LearnerState learner = kind.equals(LearnerFile.LEARNER) || root.has("learner")
                ? LearnerJsonDecoder.learner(root.object("learner"), expectedPerceptions) : null;
        Map<String, String> task = strings(root, "task");
        Map<String, String> settings = strings(root, "settings");
        Map<String, LearnerState> learners = new LinkedHashMap<>();
        if (root.has("learners")) {
            JsonObject l = root.object("learners");
            for (String name : l.names()) {
                learners.put(name, LearnerJsonDecoder.learner(l.object(name), 0));
            }
        }
        Map<String, LearnerFile.Table> tables = new LinkedHashMap<>();
        if (root.has("tables")) {
            JsonObject t = root.object("tables");
            for (String name : t.names()) {
                tables.put(name, table(t.object(name)));
            }
        }
        root.requireNoOtherFields();
        try {
            return new LearnerFile.Contents(kind, learner, task, settings, learners, tables);
        } catch (IllegalArgumentException e) {
            throw root.corrupted(e.getMessage(), e);
        }
    }

    private static Map<String, String> strings(JsonObject root, String field) throws InvalidLearnerFileException {
        Map<String, String> entries = new LinkedHashMap<>();
        if (root.has(field)) {
            JsonObject t = root.object(field);
            for (String name : t.names()) {
                entries.put(name, t.string(name));
            }
        }
        return entries;
    }

    private static LearnerFile.Table table(JsonObject t) throws InvalidLearnerFileException {
        List<String> columns = t.strings("columns");
        double[][] rows = t.doubleArrays("rows");
        t.requireNoOtherFields();
        try {
            return new LearnerFile.Table(columns, rows);
        } catch (IllegalArgumentException e) {
            throw t.corrupted(t.where() + ": " + e.getMessage(), e);
        }
    }
}
