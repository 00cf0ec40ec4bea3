package io.github.cnl.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * What an output directory may hold before a study ({@code sweep}, {@code compare},
 * {@code reproduce}, {@code demo}, {@code merge}) writes into it: nothing, or the files of a cnl
 * run of the same study, with its {@link PlanFile}. A directory that is not empty and has no plan
 * file is not a cnl output (a user's files, another command's models or figures): it is refused,
 * as is any directory holding a symbolic link, so that no file is written through a link. Left
 * over by cnl itself and allowed without a plan file: the lock file, the temporary files of an
 * interrupted save and an empty rows file (one with rows but no plan is refused: its rows cannot be
 * checked).
 */
public final class StudyDirectory {

    /** The sub-directory of pictures that {@code demo} and {@code reproduce} write. */
    public static final String FIGURES = "figures";

    private StudyDirectory() {
    }

    /**
     * Checks a directory that a study is about to write into.
     *
     * @param dir the directory; absent is fine
     * @param schema the study's schema
     * @throws IllegalArgumentException if it holds a symbolic link, or holds files but no plan file
     * @throws UncheckedIOException if it cannot be listed
     */
    static void check(Path dir, Schema schema) {
        if (!Files.isDirectory(dir)) {
            return;
        }
        List<Path> entries = entries(dir);
        for (Path entry : entries) {
            OutputPaths.refuseLink(entry, "file");
            if (entry.getFileName().toString().equals(FIGURES) && Files.isDirectory(entry, LinkOption.NOFOLLOW_LINKS)) {
                entries(entry).forEach(e -> OutputPaths.refuseLink(e, "file"));
            }
        }
        if (Files.exists(dir.resolve(PlanFile.NAME), LinkOption.NOFOLLOW_LINKS)) {
            return;
        }
        Path rowsFile = dir.resolve(schema.rowsFile());
        if (size(rowsFile) > 0) {
            throw new IllegalArgumentException(rowsFile + " has no " + PlanFile.NAME + " beside it (an older cnl or"
                    + " another tool wrote it), so its rows cannot be checked: use another --out");
        }
        for (Path entry : entries) {
            if (!leftOver(entry, schema)) {
                throw new IllegalArgumentException(dir + " is not empty and has no " + PlanFile.NAME + ", so it is not"
                        + " the output of a cnl " + schema.name() + " (it holds " + entry.getFileName() + "): cnl writes"
                        + " a study only into a new or empty directory or one of its own; use another --out");
            }
        }
    }

    /**
     * Refuses a study's output directory as the output of another command (models, figures).
     *
     * @param dir the directory given
     * @param option its option, e.g. {@code --save-model}
     * @throws IllegalArgumentException if it holds a plan file
     */
    public static void refuseStudy(Path dir, String option) {
        Path plan = dir.resolve(PlanFile.NAME);
        if (Files.isRegularFile(plan, LinkOption.NOFOLLOW_LINKS)) {
            String study;
            try {
                study = PlanFile.study(plan);
            } catch (IOException | IllegalArgumentException e) {
                study = "study";
            }
            throw new IllegalArgumentException(option + " " + dir + " holds the rows of a cnl " + study + " (its "
                    + PlanFile.NAME + "): give a directory of its own");
        }
    }

    private static boolean leftOver(Path entry, Schema schema) {
        String name = entry.getFileName().toString();
        if (name.equals(DirectoryLock.NAME) || name.startsWith(".") && (name.contains(".cnl-tmp-")
                || name.startsWith(".cnl-probe-"))) {
            return true;
        }
        return name.equals(schema.rowsFile()) && size(entry) == 0;
    }

    private static long size(Path file) {
        try {
            return Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS) ? Files.size(file) : 0;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
    }

    private static List<Path> entries(Path dir) {
        List<Path> entries = new ArrayList<>();
        try (DirectoryStream<Path> stream = Files.newDirectoryStream(dir)) {
            stream.forEach(entries::add);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + dir + ": " + e.getMessage(), e);
        }
        entries.sort(null);
        return entries;
    }
}
