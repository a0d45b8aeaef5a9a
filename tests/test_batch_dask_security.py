"""--scheduler and its security (issue 21 item 7): a tls:// scheduler with Dask's security
configuration works (a self-signed certificate made here, a TLS cluster on the loopback), and
an address that is not a Dask scheduler fails within the stated time with one message, exit 2.
Needs the extra hydsize[dask]; marked cluster and slow like tests/test_batch_dask.py."""

from __future__ import annotations

import datetime
import http.server
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hydsize.batch import DaskExecutor, Run, run_batch
from hydsize.batch.engine import CONNECT_GRACE
from hydsize.cli import app
from hydsize.errors import InputError
from hydsize.simulation import VerificationLimits, step_train, thesis_as_built_parameters

distributed = pytest.importorskip("distributed")
x509 = pytest.importorskip("cryptography.x509")

pytestmark = [pytest.mark.cluster, pytest.mark.slow]
TIMEOUT = 2.0  # [s] the connection timeout the tests give (SCHEDULER_TIMEOUT is 10 s)


def _self_signed(folder: Path) -> tuple[Path, Path]:
    """A self-signed certificate for 127.0.0.1 (CA, server and client at once) and its key."""
    import ipaddress

    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    key = ec.generate_private_key(ec.SECP256R1())
    name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "hydsize test")])
    now = datetime.datetime.now(datetime.UTC)
    cert = (x509.CertificateBuilder().subject_name(name).issuer_name(name)
            .public_key(key.public_key()).serial_number(x509.random_serial_number())
            .not_valid_before(now - datetime.timedelta(minutes=5))
            .not_valid_after(now + datetime.timedelta(days=1))
            .add_extension(x509.SubjectAlternativeName(
                [x509.DNSName("localhost"), x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]),
                critical=False)
            .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
            .sign(key, hashes.SHA256()))
    cert_file, key_file = folder / "cert.pem", folder / "key.pem"
    cert_file.write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    key_file.write_bytes(key.private_bytes(serialization.Encoding.PEM,
                                           serialization.PrivateFormat.PKCS8,
                                           serialization.NoEncryption()))
    return cert_file, key_file


def _security(cert: Path, key: Path) -> object:
    return distributed.security.Security(
        tls_ca_file=str(cert), tls_client_cert=str(cert), tls_client_key=str(key),
        tls_scheduler_cert=str(cert), tls_scheduler_key=str(key),
        tls_worker_cert=str(cert), tls_worker_key=str(key), require_encryption=True)


@pytest.fixture(scope="module")
def tls_cluster(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[object, Path, Path]]:
    cert, key = _self_signed(tmp_path_factory.mktemp("tls"))
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  protocol="tls://", host="127.0.0.1",
                                  dashboard_address="127.0.0.1:0",
                                  security=_security(cert, key)) as c:
        yield c, cert, key


def _runs() -> list[Run]:
    p, sc, lim = thesis_as_built_parameters(), step_train(0.05), VerificationLimits.thesis()
    return [Run(i, p.replace(fluid={"bulk_modulus": b}), sc, limits=lim)
            for i, b in enumerate((1.2e9, 1.4e9))]


def _columns(results: list) -> list:  # type: ignore[type-arg]
    return [(r.run_id, r.status, dict(r.metrics), dict(r.checks)) for r in results]


def test_tls_scheduler_with_a_security_object(tls_cluster) -> None:  # type: ignore[no-untyped-def]
    cluster, cert, key = tls_cluster
    assert cluster.scheduler_address.startswith("tls://127.0.0.1:")
    ex = DaskExecutor.connect(cluster.scheduler_address, security=_security(cert, key))
    try:
        on_tls = run_batch(_runs(), executor=ex)
    finally:
        ex.shutdown()
    assert _columns(on_tls) == _columns(run_batch(_runs(), jobs=1))


def test_tls_scheduler_from_dasks_configuration(tls_cluster,  # type: ignore[no-untyped-def]
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    """`hydsize sweep --scheduler tls://…` with the certificates in Dask's configuration
    (the DASK_DISTRIBUTED__COMM__TLS__… variables), as `dask worker` reads them."""
    import dask

    cluster, cert, key = tls_cluster
    with dask.config.set({"distributed.comm.tls.ca-file": str(cert),
                          "distributed.comm.tls.client.cert": str(cert),
                          "distributed.comm.tls.client.key": str(key)}):
        ex = DaskExecutor.connect(cluster.scheduler_address)
        try:
            assert ex.workers == 1
        finally:
            ex.shutdown()


def test_tls_without_certificates_is_one_message(tls_cluster) -> None:  # type: ignore[no-untyped-def]
    cluster, _cert, _key = tls_cluster
    t0 = time.perf_counter()
    with pytest.raises(InputError, match=r"^scheduler: .*tls://127\.0\.0\.1.*TLS"):
        DaskExecutor.connect(cluster.scheduler_address, timeout=TIMEOUT)
    assert time.perf_counter() - t0 < TIMEOUT + CONNECT_GRACE + 1.0


def _silent_socket() -> tuple[str, socket.socket]:
    """A TCP server that accepts and never says anything."""
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    held: list[socket.socket] = []

    def accept() -> None:
        while True:
            try:
                conn, _ = srv.accept()
            except OSError:
                return
            held.append(conn)

    threading.Thread(target=accept, daemon=True).start()
    return f"tcp://127.0.0.1:{srv.getsockname()[1]}", srv


def _http_server() -> tuple[str, http.server.ThreadingHTTPServer]:
    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), http.server.SimpleHTTPRequestHandler)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return f"tcp://127.0.0.1:{srv.server_address[1]}", srv


@pytest.mark.parametrize("server", ["silent socket", "http server"])
def test_an_address_that_is_not_a_scheduler_fails_in_time(server: str) -> None:
    address, srv = _silent_socket() if server == "silent socket" else _http_server()
    try:
        t0 = time.perf_counter()
        with pytest.raises(InputError) as info:
            DaskExecutor.connect(address, timeout=TIMEOUT)
        elapsed = time.perf_counter() - t0
    finally:
        srv.shutdown() if isinstance(srv, http.server.HTTPServer) else srv.close()
    msg = str(info.value)
    assert msg.startswith("scheduler: no Dask scheduler answered within 2 s"), msg
    assert address in msg and "not a web server" in msg
    assert elapsed < TIMEOUT + CONNECT_GRACE + 1.0


def test_sweep_cli_not_a_scheduler_exit_2_nothing_written(tmp_path: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    import hydsize.batch.engine as engine

    monkeypatch.setattr(engine, "SCHEDULER_TIMEOUT", TIMEOUT)
    address, srv = _silent_socket()
    out = tmp_path / "s"
    try:
        r = CliRunner().invoke(app, ["sweep", "--example", "thesis-as-built", "--vary",
                                     "simulation.fluid.bulk_modulus=1 GPa,1.2 GPa",
                                     "--scheduler", address, "--out", str(out)])
    finally:
        srv.close()
    assert r.exit_code == 2, r.output
    assert "no Dask scheduler answered" in r.stderr and "Traceback" not in r.output
    assert not out.exists()
