package io.github.cnl.experiment;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

/**
 * The checks every output path of a command goes through before any work: an output is never a
 * symbolic link (cnl writes no file through one, dangling or not, so nothing lands outside the file
 * or directory given), never one of the command's inputs, and a file's directory must exist (cnl
 * creates no missing directory for a file). Each check throws an {@link IllegalArgumentException}
 * whose message names the option, the path and what to do.
 */
public final class OutputPaths {

    private OutputPaths() {
    }

    /**
     * Refuses a path that is a symbolic link, whether its target exists or not.
     *
     * @param path the path
     * @param what what it is, for the message, e.g. {@code output file}
     * @throws IllegalArgumentException if it is a symbolic link
     */
    public static void refuseLink(Path path, String what) {
        if (Files.isSymbolicLink(path)) {
            String target;
            try {
                target = " (to " + Files.readSymbolicLink(path) + ")";
            } catch (IOException | UnsupportedOperationException e) {
                target = "";
            }
            throw new IllegalArgumentException(what + " " + path + " is a symbolic link" + target
                    + ": cnl writes nothing through a link; remove it, or give another path");
        }
    }

    /**
     * Whether two paths name the same file: by identity ({@link Files#isSameFile}) when both exist,
     * so that a link or another spelling of a path is seen through, else by their normalised
     * absolute paths.
     *
     * @param a a path
     * @param b another
     * @return whether they are the same file
     */
    static boolean same(Path a, Path b) {
        try {
            if (Files.exists(a) && Files.exists(b)) {
                return Files.isSameFile(a, b);
            }
        } catch (IOException e) {
            // cannot tell by identity: compare the names
        }
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }

    /**
     * Refuses an output that is also an input of the command, before any work.
     *
     * @param outOption the output's option, e.g. {@code --out}
     * @param out the output
     * @param inOption the input's option, e.g. {@code --data}
     * @param in the input, or null if not given
     * @throws IllegalArgumentException if they are the same file
     */
    static void refuseInput(String outOption, Path out, String inOption, Path in) {
        if (in != null && same(out, in)) {
            throw new IllegalArgumentException(outOption + " " + out + " is also " + inOption + ": writing it would"
                    + " destroy the input; give another " + outOption);
        }
    }

    /**
     * Checks a file that a command replaces ({@link #checkFile}), refuses it if it is one of the
     * command's inputs, and takes the lock beside it ({@link DirectoryLock#beside}), so that two
     * commands never save to one file at once.
     *
     * @param option the file's option, e.g. {@code --save-model}
     * @param file the file
     * @param inputs the command's input files by option; a null file is skipped
     * @return the lock, to be closed once the file is written
     * @throws IllegalArgumentException naming the option and the problem, or the other command
     */
    public static DirectoryLock claimFile(String option, Path file, Map<String, Path> inputs) {
        for (Map.Entry<String, Path> input : inputs.entrySet()) {
            refuseInput(option, file, input.getKey(), input.getValue());
        }
        try {
            checkFile(file);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(option + ": " + e.getMessage(), e);
        }
        try {
            return DirectoryLock.beside(file);
        } catch (IllegalStateException | IOException e) {
            throw new IllegalArgumentException(option + " " + e.getMessage(), e);
        }
    }

    /**
     * Checks that a file can be written (created or replaced) without writing it: its directory
     * must exist (it is not created) and be writable, the file must not be a symbolic link, and if
     * it exists it must be a writable file.
     *
     * @param file the file
     * @throws IllegalArgumentException naming the path and the problem
     */
    static void checkFile(Path file) {
        Path name = file.getFileName();
        if (name == null) {
            throw new IllegalArgumentException(file + " names no file");
        }
        refuseLink(file, "output file");
        Path parent = file.toAbsolutePath().getParent();
        if (!Files.exists(parent)) {
            throw new IllegalArgumentException("cannot write " + file + ": its directory " + parent
                    + " does not exist (cnl creates no directory for a file: create it first, or correct the path)");
        }
        // a parent that is a file: the directory's own check says so
        OutputDirectory.prepare(parent, name.toString());
    }
}
