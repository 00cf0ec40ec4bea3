package io.github.cnl.persist;

import io.github.cnl.core.LearnerState;
import java.lang.System.Logger.Level;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads the root object of a learner file into {@link LearnerFile.Contents}, checking in this
 * order: the format name, the version, the checksum (version 2), the learner, the task's entries,
 * the other learners, the tables, and that no other field is present. A file of version 1 has no
 * checksum: it is read, and a warning says that its content could not be verified.
 */
final class LearnerFileReader {

    private static final System.Logger LOG = System.getLogger(LearnerFile.class.getName());

    private LearnerFileReader() {
    }

    /**
     * @param root the root object
     * @param expectedPerceptions the number of perceptions required of the learner, or 0 for any
     * @return the contents
     * @throws InvalidLearnerFileException if the file is refused; the message says why
     */
    static LearnerFile.Contents read(JsonObject root, int expectedPerceptions) throws InvalidLearnerFileException {
        int version = LearnerJsonDecoder.checkFormat(root, LearnerFile.FORMAT, LearnerFile.OLDEST_VERSION,
                LearnerFile.VERSION);
        if (version == 1) {
            LearnerState learner = LearnerJsonDecoder.learner(root, 1, expectedPerceptions);
            LOG.log(Level.WARNING, "{0} is a learner file of version 1, which carries no checksum: its content "
                    + "cannot be verified; saving the learner again writes version 2, with a checksum", root.file());
            return LearnerFile.Contents.of(learner);
        }
        JsonChecksum.verify(root);
        LearnerState learner = LearnerJsonDecoder.learner(root.object("learner"), version, expectedPerceptions);
        Map<String, String> task = new LinkedHashMap<>();
        if (root.has("task")) {
            JsonObject t = root.object("task");
            for (String name : t.names()) {
                task.put(name, t.string(name));
            }
        }
        Map<String, LearnerState> learners = new LinkedHashMap<>();
        if (root.has("learners")) {
            JsonObject l = root.object("learners");
            for (String name : l.names()) {
                learners.put(name, LearnerJsonDecoder.learner(l.object(name), version, 0));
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
            return new LearnerFile.Contents(learner, task, learners, tables);
        } catch (IllegalArgumentException e) {
            throw root.corrupted(e.getMessage(), e);
        }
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
