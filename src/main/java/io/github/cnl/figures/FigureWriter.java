package io.github.cnl.figures;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/** Draws the figures of a sweep from the CSV files in one directory into another. */
@FunctionalInterface
public interface FigureWriter {

    /**
     * Writes the figures.
     *
     * @param episodesCsvDir the directory holding {@code episodes.csv} (and {@code summary.csv})
     * @param outDir where to write the pictures
     * @return the files written
     * @throws IOException if a file cannot be read or written
     */
    List<Path> write(Path episodesCsvDir, Path outDir) throws IOException;
}
