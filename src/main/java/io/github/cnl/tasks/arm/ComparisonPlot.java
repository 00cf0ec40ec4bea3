package io.github.cnl.tasks.arm;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * Draws the rows of a comparison into an image file. The drawing lives outside this package (the
 * command line's {@code CompareCommand.writeChart} draws with JFreeChart), so that the library does
 * not depend on a charting library.
 */
@FunctionalInterface
public interface ComparisonPlot {

    /**
     * @param rows the rows of a comparison, at least one, sorted as {@link InverseModelComparison#run}
     *     returns them
     * @param file the image file to write, replaced if it exists
     * @throws IOException if the file cannot be written
     */
    void write(List<ComparisonResult> rows, Path file) throws IOException;
}
