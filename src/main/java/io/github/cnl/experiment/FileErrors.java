package io.github.cnl.experiment;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

/** Why a file a user named cannot be read, in one sentence that names the option. */
public final class FileErrors {

    private FileErrors() {
    }

    /**
     * {@return why the file cannot be read: missing, not readable, a directory, or the system's reason}
     *
     * @param what the option or argument that names the file, e.g. {@code --urdf}
     * @param file the file
     * @param e what reading it threw
     */
    public static String unreadable(String what, Path file, IOException e) {
        if (e instanceof NoSuchFileException) {
            return what + " " + file + " does not exist";
        }
        if (e instanceof AccessDeniedException) {
            return "cannot read " + what + " " + file + ": permission denied";
        }
        if (Files.isDirectory(file)) {
            return what + " " + file + " is a directory, not a file";
        }
        String reason = e instanceof FileSystemException f && f.getReason() != null ? f.getReason() : e.getMessage();
        return "cannot read " + what + " " + file + ": " + reason;
    }
}
