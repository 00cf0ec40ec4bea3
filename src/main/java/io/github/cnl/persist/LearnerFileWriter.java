package io.github.cnl.persist;

import com.fasterxml.jackson.core.JsonGenerator;
import io.github.cnl.core.LearnerState;
import java.io.IOException;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Writes a learner file of version {@link LearnerFile#VERSION}: builds the document's tree, computes
 * its {@link JsonChecksum} and writes it, the checksum third after the format and the version, then
 * the kind when it is not {@value LearnerFile#LEARNER}, the learner when there is one, and the task,
 * the settings, the other learners and the tables when there are any.
 */
final class LearnerFileWriter {

    private LearnerFileWriter() {
    }

    /**
     * @param contents what to write
     * @param out where to write (flushed, not closed)
     * @throws IOException if writing fails
     */
    static void write(LearnerFile.Contents contents, OutputStream out) throws IOException {
        Map<String, Object> root = tree(contents);
        try (JsonGenerator g = JsonOutput.open(out)) {
            JsonOutput.writeTree(g, root);
            g.writeRaw('\n');
        }
    }

    /**
     * @param contents what to write
     * @return the document's tree, its checksum included
     */
    static Map<String, Object> tree(LearnerFile.Contents contents) {
        Map<String, Object> root = new LinkedHashMap<>();
        root.put("format", LearnerFile.FORMAT);
        root.put("version", JsonOutput.integer(LearnerFile.VERSION));
        root.put(JsonChecksum.FIELD, "");
        if (!contents.kind().equals(LearnerFile.LEARNER)) {
            root.put("kind", contents.kind());
        }
        if (contents.learner() != null) {
            root.put("learner", LearnerJsonWriter.learner(contents.learner()));
        }
        if (!contents.task().isEmpty()) {
            root.put("task", new LinkedHashMap<String, Object>(contents.task()));
        }
        if (!contents.settings().isEmpty()) {
            root.put("settings", new LinkedHashMap<String, Object>(contents.settings()));
        }
        if (!contents.learners().isEmpty()) {
            Map<String, Object> learners = new LinkedHashMap<>();
            for (Map.Entry<String, LearnerState> e : contents.learners().entrySet()) {
                learners.put(e.getKey(), LearnerJsonWriter.learner(e.getValue()));
            }
            root.put("learners", learners);
        }
        if (!contents.tables().isEmpty()) {
            Map<String, Object> tables = new LinkedHashMap<>();
            for (Map.Entry<String, LearnerFile.Table> e : contents.tables().entrySet()) {
                tables.put(e.getKey(), table(e.getValue()));
            }
            root.put("tables", tables);
        }
        root.put(JsonChecksum.FIELD, JsonChecksum.of(root));
        return root;
    }

    private static Map<String, Object> table(LearnerFile.Table table) {
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("columns", new ArrayList<Object>(table.columns()));
        double[][] rows = table.rows();
        List<Object> list = new ArrayList<>(rows.length);
        for (double[] row : rows) {
            list.add(JsonOutput.values(row));
        }
        o.put("rows", list);
        return o;
    }
}
