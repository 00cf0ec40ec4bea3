package io.github.cnl.experiment;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileStore;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * An output directory made ready before any work: {@link #prepare} checks the named files, creates
 * the directory if needed and proves it writable by creating and removing a probe file, so that an
 * unusable output is refused with one sentence saying why before anything runs. If the work is then
 * refused for another reason, {@link #discardIfCreated()} removes the directory it created.
 *
 * <p>Only the named directory is created, never its missing parents: a mistyped parent is refused
 * with a message naming it. No named file in it may be a symbolic link ({@link OutputPaths#refuseLink}):
 * nothing is written through one. The directory itself is the user's choice and may be a link.
 */
public final class OutputDirectory {

    private final Path dir;
    private final List<Path> created;

    private OutputDirectory(Path dir, List<Path> created) {
        this.dir = dir;
        this.created = created;
    }

    /**
     * Checks the directory and its files and creates it if needed.
     *
     * @param dir the directory, which need not exist yet (its parent must)
     * @param files names of files in it that will be replaced if they exist
     * @return the ready directory
     * @throws IllegalArgumentException naming the path and the problem, with nothing created
     */
    public static OutputDirectory prepare(Path dir, List<String> files) {
        Path absolute = dir.toAbsolutePath().normalize();
        if (Files.exists(absolute)) {
            if (!Files.isDirectory(absolute)) {
                throw new IllegalArgumentException("output " + dir + " exists and is not a directory");
            }
            for (String name : files) {
                Path file = absolute.resolve(name);
                OutputPaths.refuseLink(dir.resolve(name), "output file");
                if (Files.exists(file) && (!Files.isRegularFile(file) || !Files.isWritable(file))) {
                    throw new IllegalArgumentException("output file " + dir.resolve(name)
                            + (Files.isDirectory(file) ? " is a directory" : " is not a writable file"));
                }
            }
            probe(dir, absolute, List.of());
            return new OutputDirectory(absolute, List.of());
        }
        Path parent = absolute.getParent();
        if (parent == null || !Files.exists(parent)) {
            throw new IllegalArgumentException("cannot create directory " + dir + ": "
                    + (parent == null ? "no existing parent" : "its parent " + parent + " does not exist (cnl creates"
                            + " the named directory only: create the parent first, or correct the path)"));
        }
        if (!Files.isDirectory(parent)) {
            throw new IllegalArgumentException("cannot create directory " + dir + ": " + parent + " is not a directory");
        }
        List<Path> created = new ArrayList<>();
        try {
            Files.createDirectory(absolute);
            created.add(absolute);
        } catch (IOException e) {
            throw new IllegalArgumentException("cannot create directory " + dir + ": " + reason(e, absolute), e);
        }
        probe(dir, absolute, created);
        return new OutputDirectory(absolute, List.copyOf(created));
    }

    private static void probe(Path dir, Path absolute, List<Path> created) {
        try {
            Path probe = Files.createTempFile(absolute, ".cnl-probe-", ".tmp");
            Files.delete(probe);
        } catch (IOException e) {
            remove(created);
            throw new IllegalArgumentException("cannot write into directory " + dir + ": " + reason(e, absolute), e);
        }
    }

    private static String reason(IOException e, Path where) {
        String why;
        if (e instanceof AccessDeniedException) {
            why = "permission denied";
        } else if (e instanceof NoSuchFileException) {
            why = "no such file or directory";
        } else if (e instanceof FileSystemException f && f.getReason() != null) {
            why = f.getReason();
        } else {
            why = e.toString();
        }
        Path parent = where.getParent() == null ? where : where.getParent();
        try {
            FileStore store = Files.getFileStore(Files.exists(where) ? where : parent);
            why += store.isReadOnly() ? " (a read-only " + store.type() + " file system)"
                    : " (on a " + store.type() + " file system)";
        } catch (IOException | RuntimeException ignored) {
            // the reason alone says enough
        }
        return why;
    }

    private static void remove(List<Path> created) {
        for (int i = created.size() - 1; i >= 0; i--) {
            try {
                Files.deleteIfExists(created.get(i));
            } catch (IOException ignored) {
                // left behind empty; nothing was written into it
            }
        }
    }

    /** {@return the directory, absolute} */
    public Path path() {
        return dir;
    }

    /** {@return whether {@link #prepare} created it} */
    public boolean created() {
        return !created.isEmpty();
    }

    /** Removes the directory {@link #prepare} created, if it is still empty. */
    public void discardIfCreated() {
        remove(created);
    }

    /**
     * Checks and creates a directory for a command that writes files other than a plan's.
     *
     * @param dir the directory, which need not exist yet
     * @param files names of files in it that will be replaced if they exist
     * @return the ready directory
     * @throws IllegalArgumentException naming the path and the problem, with nothing created
     */
    public static OutputDirectory prepare(Path dir, String... files) {
        return prepare(dir, List.of(files));
    }
}
