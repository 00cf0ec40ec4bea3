package io.github.cnl.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * A file a study writes from all its rows once they are in, beside the rows file: the summary of a
 * sweep, the chart of a comparison. Its name is known before any work, so that it can be checked.
 */
public interface ResultWriter {

    /** {@return the file's name in the output directory} */
    String fileName();

    /**
     * Writes the file, replacing it.
     *
     * @param schema the rows' schema
     * @param rows every row of the rows file, sorted by cell then episode
     * @param file the file
     * @throws IOException if it cannot be written
     */
    void write(Schema schema, List<Row> rows, Path file) throws IOException;
}
