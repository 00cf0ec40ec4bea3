package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class DirectoryLockTest {

    @TempDir
    Path dir;

    @Test
    void secondLockInTheSameProcess_isRefusedUntilTheFirstIsClosed() throws Exception {
        try (DirectoryLock first = DirectoryLock.acquire(dir)) {
            assertTrue(Files.exists(dir.resolve(DirectoryLock.NAME)));
            IllegalStateException e = assertThrows(IllegalStateException.class, () -> DirectoryLock.acquire(dir));
            assertTrue(e.getMessage().startsWith(dir + " is in use by another cnl run (this process holds"),
                    e.getMessage());
            assertLockedForOtherProcesses(true);
        }
        assertLockedForOtherProcesses(false);
        DirectoryLock.acquire(dir).close();
    }

    private void assertLockedForOtherProcesses(boolean locked) throws Exception {
        Process probe = java(LockProbe.class, dir.toString()).start();
        assertEquals(locked ? "refused" : "free", new BufferedReader(new InputStreamReader(probe.getInputStream(),
                StandardCharsets.UTF_8)).readLine());
        probe.waitFor(30, TimeUnit.SECONDS);
    }

    private static ProcessBuilder java(Class<?> main, String arg) {
        return new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
                System.getProperty("java.class.path"), main.getName(), arg).redirectErrorStream(true);
    }

    @Test
    void lockHeldByAnotherProcess_isRefused_andFreedWhenThatProcessDies() throws Exception {
        Process holder = java(LockHolder.class, dir.toString()).start();
        try {
            BufferedReader out = new BufferedReader(new InputStreamReader(holder.getInputStream(),
                    StandardCharsets.UTF_8));
            assertEquals("locked", out.readLine());
            IllegalStateException e = assertThrows(IllegalStateException.class, () -> DirectoryLock.acquire(dir));
            assertTrue(e.getMessage().contains("(process " + holder.pid() + " holds"), e.getMessage());
        } finally {
            holder.destroyForcibly();
            holder.waitFor(30, TimeUnit.SECONDS);
        }
        DirectoryLock.acquire(dir).close();
    }

    /** Says whether the lock of a directory is free for this process, and takes nothing. */
    public static final class LockProbe {
        private LockProbe() {
        }

        public static void main(String[] args) throws Exception {
            try (DirectoryLock lock = DirectoryLock.acquire(Path.of(args[0]))) {
                System.out.println("free");
            } catch (IllegalStateException e) {
                System.out.println("refused");
            }
        }
    }

    /** Takes the lock of a directory, says so, and holds it until killed. */
    public static final class LockHolder {
        private LockHolder() {
        }

        public static void main(String[] args) throws Exception {
            try (DirectoryLock lock = DirectoryLock.acquire(Path.of(args[0]))) {
                System.out.println("locked");
                System.out.flush();
                Thread.sleep(TimeUnit.MINUTES.toMillis(5));
            }
        }
    }
}
