package io.github.cnl.experiment;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The exclusive right to write into an output directory: an operating-system lock on the file
 * {@value #NAME} in it, held until {@link #close()}. The operating system releases the lock of a
 * process that dies, so a killed run never blocks the next one; a second writer, in another process
 * or in this one, is refused at once. The file stays (empty but for the holder's process id): removing
 * it on release would let a late writer lock a file no longer in the directory.
 *
 * <p>An operating-system lock belongs to a process, and POSIX drops all of a process's locks on a
 * file when any of its descriptors of that file is closed; so the directories this process holds
 * are also kept in one process-wide set, checked before the lock file is ever opened a second time.
 * That set mirrors the operating system's own lock table for this process; it is the only
 * process-wide state of the engine.
 */
final class DirectoryLock implements Closeable {

    /** The lock file's name. */
    public static final String NAME = ".cnl-lock";

    private static final Set<Path> HELD_HERE = ConcurrentHashMap.newKeySet();

    private final Path file;
    private final FileChannel channel;
    private final FileLock lock;

    private DirectoryLock(Path file, FileChannel channel, FileLock lock) {
        this.file = file;
        this.channel = channel;
        this.lock = lock;
    }

    /**
     * Locks a prepared output directory, or removes it again if it was created for this and cannot
     * be locked.
     *
     * @param out the prepared output directory
     * @return the held lock
     * @throws IllegalArgumentException if another writer holds the directory or the lock cannot be
     *     taken (the message says which)
     */
    static DirectoryLock claim(OutputDirectory out) {
        try {
            return acquire(out.path());
        } catch (IllegalStateException | IOException e) {
            out.discardIfCreated();
            throw new IllegalArgumentException(e.getMessage(), e);
        }
    }

    /**
     * Takes the lock of a directory that exists.
     *
     * @param dir the directory
     * @return the lock
     * @throws IllegalStateException if another writer holds it
     * @throws IOException if the lock file cannot be created or written
     */
    public static DirectoryLock acquire(Path dir) throws IOException {
        Path file = dir.toAbsolutePath().normalize().resolve(NAME);
        if (!HELD_HERE.add(file)) {
            throw inUse(dir, file, "this process");
        }
        try {
            FileChannel channel = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ,
                    StandardOpenOption.WRITE);
            FileLock lock;
            try {
                lock = channel.tryLock();
            } catch (OverlappingFileLockException e) {
                lock = null;
            } catch (IOException | RuntimeException e) {
                channel.close();
                throw e;
            }
            if (lock == null) {
                channel.close();
                throw inUse(dir, file, holder(file));
            }
            channel.truncate(0);
            channel.write(ByteBuffer.wrap(Long.toString(ProcessHandle.current().pid()).getBytes(StandardCharsets.UTF_8)),
                    0);
            return new DirectoryLock(file, channel, lock);
        } catch (IOException | RuntimeException e) {
            HELD_HERE.remove(file);
            throw e;
        }
    }

    private static String holder(Path file) {
        try {
            String pid = Files.readString(file, StandardCharsets.UTF_8).strip();
            return pid.isEmpty() ? "another process" : "process " + pid;
        } catch (IOException e) {
            return "another process";
        }
    }

    private static IllegalStateException inUse(Path dir, Path file, String who) {
        return new IllegalStateException(dir + " is in use by another cnl run (" + who + " holds " + file
                + "): wait for it to finish, or use another --out");
    }

    /** Releases the lock. */
    @Override
    public void close() throws IOException {
        try {
            lock.release();
        } finally {
            try {
                channel.close();
            } finally {
                HELD_HERE.remove(file);
            }
        }
    }
}
