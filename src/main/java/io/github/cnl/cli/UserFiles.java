package io.github.cnl.cli;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import picocli.CommandLine.Model.CommandSpec;

/** The files a user names on the command line: refusing them on one line, before any work. */
final class UserFiles {

    private UserFiles() {
    }

    /**
     * Prints why an input is refused, on one line of the command's error stream.
     *
     * @return the usage exit code, {@link CnlCommand#USAGE}
     */
    static int refuse(CommandSpec spec, String message) {
        Cli.warn(spec, Cli.firstLine(message));
        return CnlCommand.USAGE;
    }

    /** Why a file named by {@code what} cannot be read, in one sentence. */
    static String unreadable(String what, Path file, IOException e) {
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
