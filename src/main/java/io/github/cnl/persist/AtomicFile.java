package io.github.cnl.persist;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;

/**
 * Replaces a file atomically: the content goes to a temporary file in the same directory, which is
 * forced to the device and then renamed over the target. A failure at any point leaves the previous
 * target untouched and removes the temporary file, so a crash during a save never destroys the last
 * good save (at worst a stale {@code .<name>.<pid>-<k>.tmp} file remains after a crash of the JVM).
 * Every file cnl writes (learners, CSV tables, pictures) goes through here.
 */
public final class AtomicFile {

    /** What to write into the temporary file. */
    @FunctionalInterface
    public interface Content {
        /**
         * @param out the temporary file's stream (buffered; flushed and closed by the caller)
         * @throws IOException if writing fails
         */
        void writeTo(OutputStream out) throws IOException;
    }

    private static final int MAX_ATTEMPTS = 1000;

    private AtomicFile() {
    }

    /**
     * Writes a text file atomically, in UTF-8.
     *
     * @param target the file to create or replace
     * @param text its content
     * @throws IOException if writing, forcing or renaming fails; the target is then unchanged
     */
    public static void writeString(Path target, String text) throws IOException {
        write(target, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    /**
     * @param target the file to create or replace
     * @param content what to write
     * @throws IOException if writing, forcing or renaming fails; the target is then unchanged
     */
    public static void write(Path target, Content content) throws IOException {
        Path absolute = target.toAbsolutePath();
        Path dir = absolute.getParent();
        if (dir == null || absolute.getFileName() == null) {
            throw new IOException(target + " is not a file path");
        }
        Path tmp = createTemporary(dir, "." + absolute.getFileName() + "." + ProcessHandle.current().pid() + "-");
        try {
            try (FileChannel channel = FileChannel.open(tmp, StandardOpenOption.WRITE);
                    OutputStream out = new BufferedOutputStream(Channels.newOutputStream(channel), 1 << 16)) {
                content.writeTo(out);
                out.flush();
                channel.force(true);
            }
            try {
                Files.move(tmp, absolute, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, absolute, StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (Throwable failure) {
            try {
                Files.deleteIfExists(tmp);
            } catch (IOException e) {
                failure.addSuppressed(e);
            }
            throw failure;
        }
        forceDirectory(dir);
    }

    /** Creates an empty temporary file with the platform's default permissions (unlike Files.createTempFile). */
    private static Path createTemporary(Path dir, String prefix) throws IOException {
        for (int k = 0;; k++) {
            Path tmp = dir.resolve(prefix + k + ".tmp");
            try {
                Files.newByteChannel(tmp, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE).close();
                return tmp;
            } catch (FileAlreadyExistsException e) {
                if (k + 1 >= MAX_ATTEMPTS) {
                    throw e;
                }
            }
        }
    }

    /** Makes the rename durable where the platform allows forcing a directory (POSIX); elsewhere a no-op. */
    private static void forceDirectory(Path dir) {
        try (FileChannel ch = FileChannel.open(dir, StandardOpenOption.READ)) {
            ch.force(true);
        } catch (IOException | UnsupportedOperationException e) {
            // not supported on this platform (Windows); the rename itself is already atomic
        }
    }
}
