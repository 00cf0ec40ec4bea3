package io.github.cnl.experiment;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** Checks, before anything is written, that a directory exists and is writable or can be created. */
public final class OutputDirectory {

    private OutputDirectory() {
    }

    /**
     * Checks that files can be written into {@code dir}, creating nothing.
     *
     * @param dir the directory, which need not exist yet
     * @param files names of files in it that will be replaced, if they exist
     * @throws IllegalArgumentException naming the path and the problem
     */
    public static void checkWritable(Path dir, String... files) {
        Path absolute = dir.toAbsolutePath().normalize();
        if (Files.exists(absolute)) {
            if (!Files.isDirectory(absolute)) {
                throw new IllegalArgumentException("output " + dir + " exists and is not a directory");
            }
            if (!Files.isWritable(absolute)) {
                throw new IllegalArgumentException("output directory " + dir + " is not writable");
            }
            for (String name : files) {
                Path file = absolute.resolve(name);
                if (Files.exists(file) && (!Files.isRegularFile(file) || !Files.isWritable(file))) {
                    throw new IllegalArgumentException("output file " + dir.resolve(name)
                            + " is not a writable file");
                }
            }
            return;
        }
        Path parent = absolute.getParent();
        while (parent != null && !Files.exists(parent)) {
            parent = parent.getParent();
        }
        if (parent == null || !Files.isDirectory(parent)) {
            throw new IllegalArgumentException("output directory " + dir + " cannot be created: "
                    + (parent == null ? "no existing parent" : parent + " is not a directory"));
        }
        if (!Files.isWritable(parent)) {
            throw new IllegalArgumentException("output directory " + dir + " cannot be created: "
                    + parent + " is not writable");
        }
    }

    /**
     * Creates the directory and its parents after {@link #checkWritable(Path, String...)}.
     *
     * @param dir the directory
     * @throws IOException if it cannot be created
     */
    public static void create(Path dir) throws IOException {
        Files.createDirectories(dir.toAbsolutePath().normalize());
    }
}
